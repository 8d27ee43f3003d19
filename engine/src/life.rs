//! Life values: infinite action sequences kept as their base-M digits.
//!
//! An f64 holds 53 bits but a rollout reads `horizon` digits (often hundreds), so a life
//! value is its digit sequence: a finite prefix followed by one digit repeated forever. The
//! prefix is packed into 64-bit words, most significant digit first, 1 bit a digit for
//! M = 2, 2 bits for M = 3 and 4, 4 bits up to M = 16; the packing is private, so it can
//! change without touching any caller. Many random lives of one horizon share one buffer
//! ([`Lives`]), so drawing them allocates nothing per life.
//!
//! What a life value is, and how its digits are drawn: docs/design.md §1 and §11.

use crate::rng::Pcg64;
use num_bigint::BigUint;
use rand_core::Rng;
use rayon::prelude::*;

/// Draws below which [`Lives::random`] draws on the calling thread alone.
const PARALLEL_DRAWS: usize = 1 << 14;

/// The largest number of actions a life value's digits can stand for.
pub const MAX_BASE: u8 = 16;

/// A life value; `W` holds its packed words (its own, or a borrowed slice of [`Lives`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Life<W = Vec<u64>> {
    /// M: the base of the digits.
    base: u8,
    /// log2 of the stored bits per digit (0, 1 or 2).
    width: u8,
    /// The prefix, packed; the bits after its last digit are zero.
    words: W,
    /// The number of digits in the prefix.
    len: usize,
    /// The digit repeated after the prefix.
    tail: u8,
}

/// For each base M: the digits one u64 holds (the largest g with M^g <= 2^64), and the
/// digits that fix a value to within 2^-128 (the smallest K with M^K >= 2^128).
const FIXED_POINT: [(u8, u8); MAX_BASE as usize + 1] = fixed_point_table();

const fn fixed_point_table() -> [(u8, u8); MAX_BASE as usize + 1] {
    let mut table = [(0, 0); MAX_BASE as usize + 1];
    let mut m = 2;
    while m <= MAX_BASE as usize {
        let (mut chunk, mut power) = (0u8, 1u128);
        while power * (m as u128) <= 1 << 64 {
            power *= m as u128;
            chunk += 1;
        }
        let (mut needed, mut power) = (0u8, 1u128);
        while let Some(next) = power.checked_mul(m as u128) {
            power = next;
            needed += 1;
        }
        table[m] = (chunk, needed + 1);
        m += 1;
    }
    table
}

/// log2 of the bits a stored digit of base M takes.
fn width_of(base: u8) -> u8 {
    assert!(
        (2..=MAX_BASE).contains(&base),
        "base {base} is not in 2..={MAX_BASE}"
    );
    match base {
        2 => 0,
        3 | 4 => 1,
        _ => 2,
    }
}

/// Packs digits into words, most significant first.
struct Packer {
    width: u8,
    words: Vec<u64>,
    len: usize,
}

impl Packer {
    fn new(base: u8, capacity: usize) -> Self {
        let width = width_of(base);
        Self {
            width,
            words: Vec::with_capacity((capacity << width).div_ceil(64)),
            len: 0,
        }
    }

    #[inline]
    fn push(&mut self, digit: u8) {
        let offset = (self.len << self.width) & 63;
        let bits = u64::from(digit) << (64 - (1 << self.width) - offset);
        match self.words.last_mut() {
            Some(word) if offset != 0 => *word |= bits,
            _ => self.words.push(bits),
        }
        self.len += 1;
    }

    /// Appends `horizon` random digits by [`Life::random`]'s rule.
    fn push_random(&mut self, base: u8, horizon: usize, rng: &mut Pcg64) {
        let end = self.len + horizon;
        if base.is_power_of_two() {
            let bits = base.trailing_zeros() as usize;
            if 1 << self.width == bits {
                // the draw is already the packed word (the packer is at a word's start)
                let per_word = 64 / bits;
                while self.len < end {
                    let take = (end - self.len).min(per_word);
                    let word = rng.next_u64();
                    let kept = take * bits;
                    self.words.push(if kept == 64 {
                        word
                    } else {
                        word & !(u64::MAX >> kept)
                    });
                    self.len += take;
                }
            } else {
                let per_draw = 64 / bits;
                let mask = u64::from(base) - 1;
                while self.len < end {
                    let take = (end - self.len).min(per_draw);
                    let word = rng.next_u64();
                    for i in 0..take {
                        self.push(((word >> (64 - bits * (i + 1))) & mask) as u8);
                    }
                }
            }
        } else {
            let digit =
                |rng: &mut Pcg64| ((u128::from(rng.next_u64()) * u128::from(base)) >> 64) as u64;
            let bits = 1 << self.width;
            let per_word = 64 / bits;
            if self.len.is_multiple_of(per_word) {
                // whole words at once, the packer being at a word's start
                while self.len < end {
                    let take = (end - self.len).min(per_word);
                    let mut word = 0;
                    for i in 0..take {
                        word |= digit(rng) << (64 - bits * (i + 1));
                    }
                    self.words.push(word);
                    self.len += take;
                }
            } else {
                for _ in 0..horizon {
                    self.push(digit(rng) as u8);
                }
            }
        }
    }

    /// The draws [`Packer::push_random`] takes for `horizon` digits.
    fn draws(base: u8, horizon: usize) -> usize {
        if base.is_power_of_two() {
            horizon.div_ceil(64 / base.trailing_zeros() as usize)
        } else {
            horizon
        }
    }

    /// Moves on to the start of the next word, so the next digit opens a new one.
    fn align(&mut self) {
        let per_word = 64 >> self.width;
        self.len = self.len.div_ceil(per_word) * per_word;
    }

    fn finish(self, base: u8, tail: u8) -> Life {
        assert!(tail < base, "tail digit {tail} is not below {base}");
        Life {
            base,
            width: self.width,
            words: self.words,
            len: self.len,
            tail,
        }
    }
}

impl Life {
    /// The digits `digits` (each below `base`) followed by `tail` repeated forever.
    pub fn new(base: u8, digits: &[u8], tail: u8) -> Self {
        let width = width_of(base);
        let bits = 1 << width;
        let words = digits
            .chunks(64 >> width)
            .map(|chunk| {
                chunk.iter().enumerate().fold(0u64, |word, (i, &d)| {
                    assert!(d < base, "digit {d} is not below {base}");
                    word | u64::from(d) << (64 - bits * (i + 1))
                })
            })
            .collect();
        assert!(tail < base, "tail digit {tail} is not below {base}");
        Self {
            base,
            width,
            words,
            len: digits.len(),
            tail,
        }
    }

    /// The node k / M^order: the `order` base-M digits of k, most significant first, then
    /// zeros. k = M^order is the node l = 1, kept as the digit M - 1 forever (the limit
    /// from the left).
    pub fn node(base: u8, k: u64, order: u32) -> Self {
        let count = u64::from(base).pow(order);
        assert!(k <= count, "node {k} is past {base}^{order}");
        if k == count {
            return Self::new(base, &[], base - 1);
        }
        // M^order fits a u64, so order <= 64
        let mut digits = [0u8; 64];
        let digits = &mut digits[..order as usize];
        let mut rest = k;
        for d in digits.iter_mut().rev() {
            *d = (rest % u64::from(base)) as u8;
            rest /= u64::from(base);
        }
        Self::new(base, digits, 0)
    }

    /// The M^order + 1 nodes of level `order`, left to right.
    pub fn nodes(base: u8, order: u32) -> Vec<Self> {
        (0..=u64::from(base).pow(order))
            .map(|k| Self::node(base, k, order))
            .collect()
    }

    /// A random life value of `horizon` independent uniform digits, then zeros. For
    /// M = 2^b each 64-bit draw gives floor(64 / b) digits of b bits, most significant
    /// first; for any other M each digit takes its own draw u, d = floor(u M / 2^64).
    pub fn random(base: u8, horizon: usize, rng: &mut Pcg64) -> Self {
        let mut packer = Packer::new(base, horizon);
        packer.push_random(base, horizon, rng);
        packer.finish(base, 0)
    }

    /// The first `n` base-M digits of a real l in [0, 1), exactly (l = 1 and above give
    /// the node l = 1, the digit M - 1 forever).
    pub fn from_f64(base: u8, l: f64, n: usize) -> Self {
        if l >= 1.0 {
            return Self::new(base, &[], base - 1);
        }
        let l = l.max(0.0);
        let mut packer = Packer::new(base, n);
        if base.is_power_of_two() {
            // multiplying by a power of two and taking the integer part are exact in f64
            let m = f64::from(base);
            let mut rest = l;
            for _ in 0..n {
                rest *= m;
                let digit = rest.floor();
                rest -= digit;
                packer.push(digit as u8);
            }
        } else {
            // l = mantissa / 2^shift exactly; each digit is the integer part of M times the rest
            let bits = l.to_bits();
            let exponent = ((bits >> 52) & 0x7ff) as i64;
            let (mantissa, shift) = if exponent == 0 {
                (bits & ((1 << 52) - 1), 1074)
            } else {
                (
                    (bits & ((1 << 52) - 1)) | (1 << 52),
                    (1075 - exponent) as u64,
                )
            };
            let mut rest = BigUint::from(mantissa);
            let below = (BigUint::from(1u8) << shift) - 1u8;
            for _ in 0..n {
                rest *= base;
                let digit = &rest >> shift;
                rest &= &below;
                packer.push(digit.iter_u32_digits().next().unwrap_or(0) as u8);
            }
        }
        packer.finish(base, 0)
    }
}

impl<W: AsRef<[u64]>> Life<W> {
    /// M: the base of the digits (the number of actions).
    pub fn base(&self) -> u8 {
        self.base
    }

    /// Digit k: the action taken at step k.
    #[inline]
    pub fn digit(&self, k: usize) -> u8 {
        if k < self.len {
            let bit = k << self.width;
            let word = self.words.as_ref()[bit >> 6] << (bit & 63);
            (word >> (64 - (1u32 << self.width))) as u8
        } else {
            self.tail
        }
    }

    /// The first n digits.
    pub fn prefix(&self, n: usize) -> Vec<u8> {
        (0..n).map(|k| self.digit(k)).collect()
    }

    /// The life value after the first n actions: {M^n l}, the digits shifted left by n.
    pub fn shifted(&self, n: usize) -> Life {
        let rest: Vec<u8> = (n..self.len.max(n)).map(|k| self.digit(k)).collect();
        Life::new(self.base, &rest, self.tail)
    }

    /// φ_N: the real number of the first n digits alone.
    pub fn prefix_value(&self, n: usize) -> f64 {
        Life::new(self.base, &self.prefix(n), 0).value()
    }

    /// The real number of the digit sequence, correctly rounded to f64 (to nearest, ties
    /// to even).
    pub fn value(&self) -> f64 {
        let all_ones = self.tail == self.base - 1;
        if self.base.is_power_of_two() && (self.tail == 0 || all_ones) {
            let bits = self.base.trailing_zeros() as usize;
            if self.tail == 0 && bits == 1 << self.width {
                // the packed words are already the binary fraction
                return binary_value(self.words.as_ref());
            }
            let mut words = self.binary_words(bits);
            let count = self.len * bits;
            if all_ones && !increment(&mut words, count) {
                return 1.0;
            }
            return binary_value(&words);
        }
        self.certified_value().unwrap_or_else(|| self.exact_value())
    }

    /// The prefix as a bit string (b bits a digit, most significant first), as a binary
    /// fraction.
    fn binary_words(&self, bits: usize) -> Vec<u64> {
        if bits == 1 << self.width {
            return self.words.as_ref().to_vec();
        }
        let mut words = vec![0u64; (self.len * bits).div_ceil(64)];
        for k in 0..self.len {
            let digit = u64::from(self.digit(k));
            for i in 0..bits {
                let bit = k * bits + i;
                words[bit >> 6] |= ((digit >> (bits - 1 - i)) & 1) << (63 - (bit & 63));
            }
        }
        words
    }

    /// The value from the first K digits, where M^-K <= 2^-128, in 128-bit fixed point: x
    /// is below the true value by less than 3 units of 2^-128 (two for the truncated
    /// divisions, one for the digits left out). When x and x + 3 round to the same f64,
    /// so does the value between them; otherwise None.
    fn certified_value(&self) -> Option<f64> {
        let m = u128::from(self.base);
        let (chunk, needed) = FIXED_POINT[usize::from(self.base)];
        let (chunk, needed) = (usize::from(chunk), usize::from(needed));
        let (mut hi, mut lo) = (0u64, 0u64);
        let mut end = needed;
        while end > 0 {
            let start = (end - 1) / chunk * chunk;
            let mut c = 0u128;
            for k in start..end {
                c = c * m + u128::from(self.digit(k));
            }
            let d = m.pow((end - start) as u32);
            let upper = (c << 64) | u128::from(hi);
            let (q1, r1) = (upper / d, upper % d);
            let lower = (r1 << 64) | u128::from(lo);
            (hi, lo) = (q1 as u64, (lower / d) as u64);
            end = start;
        }
        let x = (u128::from(hi) << 64) | u128::from(lo);
        let top = x.checked_add(3)?;
        let scale = f64::from_bits((1023 - 128) << 52);
        let (below, above) = (x as f64 * scale, top as f64 * scale);
        (x > 0 && below == above).then_some(below)
    }

    /// The value as the fraction (P (M - 1) + t) / ((M - 1) M^n) of big integers (P the
    /// prefix read as an integer, n its length, t the tail), rounded once.
    fn exact_value(&self) -> f64 {
        let m = u32::from(self.base);
        let mut prefix = BigUint::from(0u8);
        let mut power = BigUint::from(1u8);
        for k in 0..self.len {
            prefix = prefix * m + u32::from(self.digit(k));
            power *= m;
        }
        let numerator = prefix * (m - 1) + u32::from(self.tail);
        round_ratio(&numerator, &(power * (m - 1)))
    }
}

/// What a rollout reads of a life value: its digits, one action per step.
pub trait Digits {
    fn digit(&self, k: usize) -> u8;
}

impl<W: AsRef<[u64]>> Digits for Life<W> {
    #[inline]
    fn digit(&self, k: usize) -> u8 {
        Life::digit(self, k)
    }
}

impl<D: Digits + ?Sized> Digits for &D {
    #[inline]
    fn digit(&self, k: usize) -> u8 {
        (**self).digit(k)
    }
}

/// Random life values of one base and horizon side by side in one buffer: life i is drawn
/// exactly as the i-th of as many [`Life::random`] calls, with no allocation of its own.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Lives {
    base: u8,
    width: u8,
    horizon: usize,
    /// Words per life (each starts on a word of its own).
    stride: usize,
    count: usize,
    words: Vec<u64>,
}

impl Lives {
    /// `count` random lives of `horizon` digits, drawn one after another from `rng`. Many
    /// are drawn in parts on rayon, each part from a copy of the stream moved on past the
    /// draws of the lives before it (a life takes a fixed number of draws), so the digits
    /// and the stream left in `rng` are those of drawing them one by one.
    pub fn random(base: u8, horizon: usize, count: usize, rng: &mut Pcg64) -> Self {
        let width = width_of(base);
        let stride = (horizon << width).div_ceil(64);
        let draws = Packer::draws(base, horizon);
        let draw_part = |first: usize, lives: usize, rng: &mut Pcg64| {
            let mut packer = Packer::new(base, 0);
            packer.words.reserve_exact(stride * lives);
            for _ in first..first + lives {
                packer.push_random(base, horizon, rng);
                packer.align();
            }
            packer.words
        };
        let words = if count * draws < PARALLEL_DRAWS {
            draw_part(0, count, rng)
        } else {
            let part = PARALLEL_DRAWS.div_ceil(draws);
            let parts: Vec<Vec<u64>> = (0..count.div_ceil(part))
                .into_par_iter()
                .map(|p| {
                    let mut rng = rng.clone();
                    rng.advance((p * part * draws) as u128);
                    draw_part(p * part, part.min(count - p * part), &mut rng)
                })
                .collect();
            rng.advance((count * draws) as u128);
            parts.concat()
        };
        debug_assert_eq!(words.len(), stride * count);
        Self {
            base,
            width,
            horizon,
            stride,
            count,
            words,
        }
    }

    pub fn len(&self) -> usize {
        self.count
    }

    /// Whether these are `count` lives of base `base` and `horizon` digits.
    pub fn are(&self, base: u8, horizon: usize, count: usize) -> bool {
        (self.base, self.horizon, self.count) == (base, horizon, count)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Life i, borrowed.
    pub fn get(&self, i: usize) -> Life<&[u64]> {
        Life {
            base: self.base,
            width: self.width,
            words: &self.words[i * self.stride..(i + 1) * self.stride],
            len: self.horizon,
            tail: 0,
        }
    }

    pub fn iter(&self) -> impl ExactSizeIterator<Item = Life<&[u64]>> {
        (0..self.len()).map(|i| self.get(i))
    }
}

/// Adds one unit in the last place of a `count`-bit binary fraction; false when it carries
/// out (the fraction was all ones: the value is 1).
fn increment(words: &mut [u64], count: usize) -> bool {
    let Some(last) = count.checked_sub(1) else {
        return false;
    };
    let mut index = last >> 6;
    let mut add = 1u64 << (63 - (last & 63));
    loop {
        let (sum, carry) = words[index].overflowing_add(add);
        words[index] = sum;
        if !carry {
            return true;
        }
        if index == 0 {
            return false;
        }
        index -= 1;
        add = 1;
    }
}

/// A finite binary fraction (bit i worth 2^-(i+1)), correctly rounded: 64 bits from the
/// leading one, so the 53 kept bits, the round bit and the sticky bit below it all fall
/// inside the window (its start capped where 2^-(start + 64) is still a normal f64).
fn binary_value(words: &[u64]) -> f64 {
    let Some(first) = words.iter().position(|&w| w != 0) else {
        return 0.0;
    };
    let lead = first * 64 + words[first].leading_zeros() as usize;
    let start = lead.min(958);
    let word = |i: usize| words.get(i).copied().unwrap_or(0);
    let (index, offset) = (start >> 6, start & 63);
    let mut mantissa = word(index) << offset;
    if offset > 0 {
        mantissa |= word(index + 1) >> (64 - offset);
    }
    // a sticky bit makes the u64 -> f64 conversion round as the infinite expansion would
    let rest_of_next = if offset > 0 {
        word(index + 1) << offset
    } else {
        word(index + 1)
    };
    if rest_of_next != 0 || words.iter().skip(index + 2).any(|&w| w != 0) {
        mantissa |= 1;
    }
    mantissa as f64 * f64::from_bits(((1023 - 64 - start) as u64) << 52)
}

/// a / b for big integers (b > 0), correctly rounded to f64.
fn round_ratio(a: &BigUint, b: &BigUint) -> f64 {
    if a.bits() == 0 {
        return 0.0;
    }
    // 2^e <= a / b < 2^(e + 1)
    let guess = a.bits() as i64 - b.bits() as i64;
    let shifted = |x: &BigUint, by: i64| -> BigUint { x << by.max(0) as u64 };
    let e = if shifted(a, -guess) < shifted(b, guess) {
        guess - 1
    } else {
        guess
    };
    // q = floor(a / b / 2^unit) has 53 bits (fewer below the normal range)
    let unit = (e - 52).max(-1074);
    let (numerator, denominator) = (shifted(a, -unit), shifted(b, unit));
    let q = &numerator / &denominator;
    let twice_rest = (numerator - &q * &denominator) << 1u8;
    let mut q = q.iter_u64_digits().next().unwrap_or(0);
    if twice_rest > denominator || (twice_rest == denominator && q & 1 == 1) {
        q += 1;
    }
    let scale = if unit >= -1022 {
        f64::from_bits(((unit + 1023) as u64) << 52)
    } else {
        f64::from_bits(1 << (unit + 1074))
    };
    q as f64 * scale
}
