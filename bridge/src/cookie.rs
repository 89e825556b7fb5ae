//! Stateless challenges, as DTLS's HelloVerifyRequest and WireGuard's cookie reply make them: a
//! responder that gets an opening message keeps nothing, and answers with a cookie only it can
//! make — a MAC, under a secret drawn when it starts, over when it was made, a fresh salt and
//! what the cookie is for (the peer's address, its id and nonce). State is allocated only when
//! the peer sends the cookie back, which proves it heard the answer at that address, lately:
//!
//! - a captured opening message replayed after the responder restarted gets a cookie the
//!   capture's second message cannot match (the secret is new), so nothing is allocated;
//! - a captured second message replayed later fails as expired ([`CookieJar::check`]);
//! - a cookie made for one address, id or nonce fails for any other.
//!
//! The cookie is 40 bytes: `issued_ns` (u64, little-endian, the responder's clock), a 16-byte
//! salt, the first 16 bytes of `HMAC-SHA256(secret, "twinsync cookie" || issued || salt || binding)`.
//! Its salt is the responder's freshness: the operator stream's key is derived from it.
//!
//! # Examples
//! ```
//! use bridge::cookie::CookieJar;
//! let jar = CookieJar::new(1_000_000_000)?;
//! let c = jar.issue(5, &[b"127.0.0.1:9", b"stream 7"])?;
//! assert!(jar.check(&c, &[b"127.0.0.1:9", b"stream 7"], 10).is_ok());
//! assert!(jar.check(&c, &[b"127.0.0.1:8", b"stream 7"], 10).is_err(), "another address");
//! assert!(jar.check(&c, &[b"127.0.0.1:9", b"stream 7"], 2_000_000_000).is_err(), "too old");
//! # Ok::<(), bridge::crypto::RandomError>(())
//! ```

use crate::crypto::{random_bytes, RandomError};
use hmac::{Hmac, Mac};
use sha2::Sha256;
use zeroize::Zeroizing;

/// Bytes of a cookie.
pub const COOKIE_LEN: usize = 40;

/// A cookie as it travels.
pub type Cookie = [u8; COOKIE_LEN];

/// Why a cookie was not taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum CookieError {
    /// Its MAC does not verify: another responder's (or this one's before a restart), another
    /// binding, or forged.
    #[error("the cookie is not one this responder made for this peer")]
    Forged,
    /// Made longer ago than the jar's lifetime (or, impossibly, after now).
    #[error("the cookie has expired")]
    Expired,
}

/// The responder's secret and its cookies' lifetime.
pub struct CookieJar {
    secret: Zeroizing<[u8; 32]>,
    lifetime_ns: u64,
}

impl core::fmt::Debug for CookieJar {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("CookieJar").field("lifetime_ns", &self.lifetime_ns).finish_non_exhaustive()
    }
}

impl CookieJar {
    /// A jar with a fresh secret; its cookies live `lifetime_ns`.
    pub fn new(lifetime_ns: u64) -> Result<Self, RandomError> {
        Ok(Self { secret: Zeroizing::new(random_bytes()?), lifetime_ns })
    }

    fn mac(&self, issued: &[u8; 8], salt: &[u8], binding: &[&[u8]]) -> [u8; 16] {
        // HMAC takes a key of any length: `new_from_slice` cannot fail
        let mut m = match <Hmac<Sha256> as Mac>::new_from_slice(&self.secret[..]) {
            Ok(m) => m,
            Err(_) => return [0; 16],
        };
        m.update(b"twinsync cookie");
        m.update(issued);
        m.update(salt);
        for b in binding {
            m.update(&(b.len() as u32).to_le_bytes());
            m.update(b);
        }
        let full = m.finalize().into_bytes();
        let mut out = [0u8; 16];
        out.copy_from_slice(&full[..16]);
        out
    }

    /// A cookie for `binding`, made at `now_ns`.
    pub fn issue(&self, now_ns: u64, binding: &[&[u8]]) -> Result<Cookie, RandomError> {
        let salt: [u8; 16] = random_bytes()?;
        let issued = now_ns.to_le_bytes();
        let mut c = [0u8; COOKIE_LEN];
        c[..8].copy_from_slice(&issued);
        c[8..24].copy_from_slice(&salt);
        c[24..].copy_from_slice(&self.mac(&issued, &salt, binding));
        Ok(c)
    }

    /// When the cookie says it was made (unchecked: [`CookieJar::check`] first).
    pub fn issued_ns(cookie: &Cookie) -> u64 {
        let mut b = [0u8; 8];
        b.copy_from_slice(&cookie[..8]);
        u64::from_le_bytes(b)
    }

    /// Whether this jar made `cookie` for `binding`, no longer than its lifetime before `now_ns`.
    pub fn check(&self, cookie: &Cookie, binding: &[&[u8]], now_ns: u64) -> Result<(), CookieError> {
        let mut issued = [0u8; 8];
        issued.copy_from_slice(&cookie[..8]);
        let want = self.mac(&issued, &cookie[8..24], binding);
        // constant time: the comparison must not tell a forger how many bytes it got right
        let diff = want.iter().zip(&cookie[24..]).fold(0u8, |d, (a, b)| d | (a ^ b));
        if diff != 0 {
            return Err(CookieError::Forged);
        }
        match now_ns.checked_sub(u64::from_le_bytes(issued)) {
            Some(age) if age <= self.lifetime_ns => Ok(()),
            _ => Err(CookieError::Expired),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cookie_holds_only_for_its_binding_its_jar_and_its_lifetime() {
        let jar = CookieJar::new(1_000).expect("random");
        let c = jar.issue(100, &[b"a", b"b"]).expect("random");
        assert_eq!(jar.check(&c, &[b"a", b"b"], 100), Ok(()));
        assert_eq!(jar.check(&c, &[b"a", b"b"], 1_100), Ok(()));
        assert_eq!(jar.check(&c, &[b"a", b"b"], 1_101), Err(CookieError::Expired));
        assert_eq!(jar.check(&c, &[b"a", b"b"], 99), Err(CookieError::Expired), "from the future");
        assert_eq!(jar.check(&c, &[b"ab"], 100), Err(CookieError::Forged), "the binding's parts are delimited");
        assert_eq!(jar.check(&c, &[b"a", b"c"], 100), Err(CookieError::Forged));
        let restarted = CookieJar::new(1_000).expect("random");
        assert_eq!(restarted.check(&c, &[b"a", b"b"], 100), Err(CookieError::Forged), "a new secret");
        for i in 0..COOKIE_LEN {
            let mut bad = c;
            bad[i] ^= 1;
            assert!(jar.check(&bad, &[b"a", b"b"], 100).is_err(), "byte {i}");
        }
        assert_ne!(c, jar.issue(100, &[b"a", b"b"]).expect("random"), "a fresh salt each time");
        assert_eq!(CookieJar::issued_ns(&c), 100);
    }
}
