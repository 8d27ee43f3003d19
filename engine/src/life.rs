//! Life values: infinite action sequences kept as their digits.
//!
//! An f64 holds 53 bits but a rollout reads `horizon` digits (often hundreds), so a life
//! value is its digit sequence: a finite prefix followed by one digit repeated forever.

use crate::rng::Pcg64;
use rand_core::Rng;

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Life {
    digits: Vec<u8>,
    tail: u8,
}

impl Life {
    /// A prefix of digits followed by `tail` repeated forever.
    pub fn new(digits: Vec<u8>, tail: u8) -> Self {
        Self { digits, tail }
    }

    /// The binary node k / 2^order: the `order` digits of k, then zeros. k = 2^order is the
    /// node l = 1, kept as ones forever (the limit from the left).
    pub fn node(k: u64, order: u32) -> Self {
        assert!(k <= 1u64 << order, "node {k} is past 2^{order}");
        if k == 1u64 << order {
            return Self::new(Vec::new(), 1);
        }
        let digits = (0..order)
            .map(|i| ((k >> (order - 1 - i)) & 1) as u8)
            .collect();
        Self::new(digits, 0)
    }

    /// The 2^order + 1 binary nodes of level `order`, left to right.
    pub fn nodes(order: u32) -> Vec<Self> {
        (0..=(1u64 << order))
            .map(|k| Self::node(k, order))
            .collect()
    }

    /// A random binary life value of `horizon` independent uniform digits, then zeros:
    /// 64 digits per generator draw, most significant bit first.
    pub fn random(horizon: usize, rng: &mut Pcg64) -> Self {
        let mut digits = Vec::with_capacity(horizon);
        while digits.len() < horizon {
            let word = rng.next_u64();
            let take = (horizon - digits.len()).min(64);
            digits.extend((0..take).map(|i| ((word >> (63 - i)) & 1) as u8));
        }
        Self::new(digits, 0)
    }

    /// The first `n` binary digits of a real l in [0, 1) (l = 1 gives all ones).
    pub fn from_f64(l: f64, n: usize) -> Self {
        if l >= 1.0 {
            return Self::new(Vec::new(), 1);
        }
        let mut rest = l.max(0.0);
        let digits = (0..n)
            .map(|_| {
                rest *= 2.0;
                let digit = u8::from(rest >= 1.0);
                rest -= f64::from(digit);
                digit
            })
            .collect();
        Self::new(digits, 0)
    }

    /// Digit k: the action taken at step k.
    #[inline]
    pub fn digit(&self, k: usize) -> u8 {
        self.digits.get(k).copied().unwrap_or(self.tail)
    }

    /// The first n digits.
    pub fn prefix(&self, n: usize) -> Vec<u8> {
        (0..n).map(|k| self.digit(k)).collect()
    }

    /// The life value after the first n actions: {M^n l}, the digits shifted left by n.
    pub fn shifted(&self, n: usize) -> Self {
        let digits = self.digits.get(n..).map(<[u8]>::to_vec).unwrap_or_default();
        Self::new(digits, self.tail)
    }

    /// The real number of a binary digit sequence, correctly rounded to f64.
    pub fn value(&self) -> f64 {
        if self.tail == 1 {
            // prefix followed by ones forever is the prefix plus one unit in its last place:
            // add it exactly (a binary increment of the prefix), then round once
            let Some(last_zero) = self.digits.iter().rposition(|&d| d == 0) else {
                return 1.0;
            };
            let mut digits = self.digits[..=last_zero].to_vec();
            digits[last_zero] = 1;
            return Self::new(digits, 0).value();
        }
        // 64 digits from the leading one, so the 53 kept bits, the round bit and the sticky
        // bit below it all fall inside the window (the start is capped where the scale
        // 2^-(start + 64) is still a normal f64)
        let Some(lead) = self.digits.iter().position(|&d| d != 0) else {
            return 0.0;
        };
        let start = lead.min(958);
        let mut mantissa = 0u64;
        for k in start..start + 64 {
            mantissa = (mantissa << 1) | u64::from(self.digit(k));
        }
        // a sticky bit makes the u64 -> f64 conversion round as the infinite expansion would
        if self.digits.iter().skip(start + 64).any(|&d| d != 0) {
            mantissa |= 1;
        }
        mantissa as f64 * f64::from_bits(((1023 - 64 - start) as u64) << 52)
    }

    /// φ_N: the real number of the first n digits alone.
    pub fn prefix_value(&self, n: usize) -> f64 {
        Self::new(self.prefix(n), 0).value()
    }
}
