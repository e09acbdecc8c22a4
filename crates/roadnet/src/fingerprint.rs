//! Short, stable names of a network's and a region partition's content (SHA-256, not a
//! std hasher: a fingerprint is stored in checkpoints and must mean the same in every build).
use sha2::{Digest, Sha256};

pub(crate) struct Hasher(Sha256);

impl Hasher {
    pub(crate) fn new() -> Self {
        Self(Sha256::new())
    }

    /// A string, length-prefixed so that ("ab", "c") and ("a", "bc") differ.
    pub(crate) fn text(&mut self, text: &str) {
        self.number(text.len() as i64);
        self.0.update(text.as_bytes());
    }

    pub(crate) fn number(&mut self, n: i64) {
        self.0.update(n.to_le_bytes());
    }

    /// `sha256:` and the first 16 hex digits.
    pub(crate) fn finish(self) -> String {
        let digest = self.0.finalize();
        let hex: String = digest[..8].iter().map(|b| format!("{b:02x}")).collect();
        format!("sha256:{hex}")
    }
}
