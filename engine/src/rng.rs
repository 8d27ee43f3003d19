//! numpy-compatible random numbers: `SeedSequence` feeding `PCG64`.
//!
//! gymnasium's `env.reset(seed=s)` draws the initial cart-pole state from
//! `numpy.random.Generator(PCG64(SeedSequence(s)))`; reproducing that stream bit for bit
//! is what makes `--seed s` mean the same state here as there. The generator core is
//! `rand_pcg::Pcg64` (XSL-RR 128/64, the same permutation and seeding as numpy's);
//! only numpy's seed hashing (`SeedSequence`) is written out here.
//!
//! Which stream each purpose draws from: docs/design.md §8.

use rand_core::Rng;
pub use rand_pcg::Pcg64;

const INIT_A: u32 = 0x43b0_d7e5;
const MULT_A: u32 = 0x931e_8875;
const INIT_B: u32 = 0x8b51_f9dd;
const MULT_B: u32 = 0x58f3_8ded;
const MIX_MULT_L: u32 = 0xca01_f9dd;
const MIX_MULT_R: u32 = 0x4973_f715;
const XSHIFT: u32 = 16;
const POOL_SIZE: usize = 4;

/// numpy's `SeedSequence(entropy, spawn_key=spawn_key)`, reduced to its entropy pool.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SeedSequence {
    pool: [u32; POOL_SIZE],
}

/// Splits an integer into little-endian 32-bit words, as numpy's `_coerce_to_uint32_array`.
fn u32_words(mut value: u64) -> Vec<u32> {
    let mut words = vec![value as u32];
    value >>= 32;
    while value > 0 {
        words.push(value as u32);
        value >>= 32;
    }
    words
}

fn hashmix(value: u32, hash_const: &mut u32) -> u32 {
    let mut value = value ^ *hash_const;
    *hash_const = hash_const.wrapping_mul(MULT_A);
    value = value.wrapping_mul(*hash_const);
    value ^ (value >> XSHIFT)
}

fn mix(x: u32, y: u32) -> u32 {
    let result = MIX_MULT_L
        .wrapping_mul(x)
        .wrapping_sub(MIX_MULT_R.wrapping_mul(y));
    result ^ (result >> XSHIFT)
}

impl SeedSequence {
    pub fn new(entropy: u64, spawn_key: &[u32]) -> Self {
        let mut assembled = u32_words(entropy);
        if !spawn_key.is_empty() && assembled.len() < POOL_SIZE {
            assembled.resize(POOL_SIZE, 0);
        }
        assembled.extend_from_slice(spawn_key);

        let mut pool = [0u32; POOL_SIZE];
        let mut hash_const = INIT_A;
        for (i, slot) in pool.iter_mut().enumerate() {
            *slot = hashmix(assembled.get(i).copied().unwrap_or(0), &mut hash_const);
        }
        for src in 0..POOL_SIZE {
            for dst in 0..POOL_SIZE {
                if src != dst {
                    pool[dst] = mix(pool[dst], hashmix(pool[src], &mut hash_const));
                }
            }
        }
        for &word in assembled.iter().skip(POOL_SIZE) {
            for slot in pool.iter_mut() {
                *slot = mix(*slot, hashmix(word, &mut hash_const));
            }
        }
        Self { pool }
    }

    /// `generate_state(n, np.uint32)`.
    pub fn generate_u32(&self, n_words: usize) -> Vec<u32> {
        let mut hash_const = INIT_B;
        (0..n_words)
            .map(|i| {
                let mut value = self.pool[i % POOL_SIZE] ^ hash_const;
                hash_const = hash_const.wrapping_mul(MULT_B);
                value = value.wrapping_mul(hash_const);
                value ^ (value >> XSHIFT)
            })
            .collect()
    }

    /// `generate_state(n, np.uint64)`: pairs of 32-bit words, low word first.
    pub fn generate_u64(&self, n_words: usize) -> Vec<u64> {
        self.generate_u32(2 * n_words)
            .chunks_exact(2)
            .map(|pair| u64::from(pair[0]) | (u64::from(pair[1]) << 32))
            .collect()
    }

    /// `numpy.random.PCG64(self)`.
    pub fn pcg64(&self) -> Pcg64 {
        let words = self.generate_u64(4);
        let state = (u128::from(words[0]) << 64) | u128::from(words[1]);
        let stream = (u128::from(words[2]) << 64) | u128::from(words[3]);
        Pcg64::new(state, stream)
    }
}

/// The generator numpy builds from `SeedSequence(seed, spawn_key=spawn_key)`.
pub fn numpy_pcg64(seed: u64, spawn_key: &[u32]) -> Pcg64 {
    SeedSequence::new(seed, spawn_key).pcg64()
}

/// numpy's `random()`: the top 53 bits of one draw, scaled into [0, 1).
pub fn uniform01(rng: &mut Pcg64) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
}

/// numpy's `uniform(low, high)`: `low + (high - low) * random()`.
pub fn uniform(rng: &mut Pcg64, low: f64, high: f64) -> f64 {
    low + (high - low) * uniform01(rng)
}

/// The stream a purpose draws from, so that adding draws to one never shifts another.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stream {
    /// Random life values and random starts drawn by a controller during an episode.
    Controller = 0,
    /// Monte-Carlo samples of the Score-life function drawn for a displayed curve.
    Curve = 1,
}

/// The generator of one purpose for a seed: numpy's `SeedSequence(seed, spawn_key=(stream,))`.
pub fn stream(seed: u64, stream: Stream) -> Pcg64 {
    numpy_pcg64(seed, &[stream as u32])
}
