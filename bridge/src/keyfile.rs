//! The pre-shared key file: 64 hexadecimal digits (32 bytes), a newline allowed, readable by its
//! owner only. A key file others can read is refused with the command that fixes it; no error
//! ever contains the key or any of the file's bytes.
//!
//! The file is opened once, without following a symbolic link (`O_NOFOLLOW`), and its type, mode
//! and owner are checked on that open descriptor (`fstat`) before it is read: nothing can swap
//! the file between the check and the read, and a link planted where the key should be is
//! refused, not followed.

use crate::crypto::Psk;
use std::io::Write;
use std::os::unix::fs::{MetadataExt, OpenOptionsExt};
use std::path::{Path, PathBuf};

/// Why a key file cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum KeyFileError {
    /// Reading it failed.
    #[error("cannot read key file {path}: {message}")]
    Read {
        /// File.
        path: PathBuf,
        /// The OS's message.
        message: String,
    },
    /// Group or others may read or write it.
    #[error(
        "key file {path} is open to others (mode {mode:03o}): a pre-shared key must be readable by its owner only; run `chmod 600 {path}`"
    )]
    TooOpen {
        /// File.
        path: PathBuf,
        /// Its permission bits.
        mode: u32,
    },
    /// Owned by another user than the one running this.
    #[error(
        "key file {path} is owned by uid {owner}, not by the user running this (uid {me}): run `chown {me} {path}`"
    )]
    NotOwner {
        /// File.
        path: PathBuf,
        /// Its owner.
        owner: u32,
        /// The effective uid of this process.
        me: u32,
    },
    /// A symbolic link.
    #[error("key file {path} is a symbolic link: a key file is read only where it is, never through a link")]
    Link {
        /// File.
        path: PathBuf,
    },
    /// Not 64 hexadecimal digits.
    #[error("key file {path} does not hold a key: expected 64 hexadecimal digits (32 bytes), e.g. from `bridge keygen --out {path}`")]
    Format {
        /// File.
        path: PathBuf,
    },
    /// Writing a new key failed.
    #[error("cannot write key file {path}: {message}")]
    Write {
        /// File.
        path: PathBuf,
        /// The OS's message.
        message: String,
    },
}

/// Reads the key in `path`, refusing a link, a file others can read and one another user owns.
pub fn load(path: &Path) -> Result<Psk, KeyFileError> {
    use std::io::Read;
    let read_err = |e: std::io::Error| KeyFileError::Read { path: path.to_path_buf(), message: e.to_string() };
    let mut f = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NOFOLLOW | libc::O_CLOEXEC | libc::O_NOCTTY)
        .open(path)
        .map_err(|e| match e.raw_os_error() {
            Some(libc::ELOOP) => KeyFileError::Link { path: path.to_path_buf() },
            _ => read_err(e),
        })?;
    // fstat of the descriptor just opened: the file that will be read
    let meta = f.metadata().map_err(read_err)?;
    if !meta.is_file() {
        return Err(KeyFileError::Read { path: path.to_path_buf(), message: "not a regular file".into() });
    }
    let mode = meta.mode() & 0o777;
    if mode & 0o077 != 0 {
        return Err(KeyFileError::TooOpen { path: path.to_path_buf(), mode });
    }
    // SAFETY: geteuid has no preconditions and cannot fail.
    let me = unsafe { libc::geteuid() };
    if meta.uid() != me {
        return Err(KeyFileError::NotOwner { path: path.to_path_buf(), owner: meta.uid(), me });
    }
    // a key is 65 bytes; a large file is not one (and is not read whole)
    let mut text = zeroize::Zeroizing::new(Vec::with_capacity(128));
    Read::take(&mut f, 4096).read_to_end(&mut text).map_err(read_err)?;
    let digits: zeroize::Zeroizing<Vec<u8>> =
        zeroize::Zeroizing::new(text.iter().copied().filter(|b| !b.is_ascii_whitespace()).collect());
    let format = || KeyFileError::Format { path: path.to_path_buf() };
    if digits.len() != 64 {
        return Err(format());
    }
    let mut key = zeroize::Zeroizing::new([0u8; 32]);
    for (i, pair) in digits.chunks(2).enumerate() {
        let hi = hex_value(pair[0]).ok_or_else(format)?;
        let lo = hex_value(pair[1]).ok_or_else(format)?;
        key[i] = (hi << 4) | lo;
    }
    Ok(Psk::from_bytes(*key))
}

fn hex_value(c: u8) -> Option<u8> {
    match c {
        b'0'..=b'9' => Some(c - b'0'),
        b'a'..=b'f' => Some(c - b'a' + 10),
        b'A'..=b'F' => Some(c - b'A' + 10),
        _ => None,
    }
}

/// Writes a fresh random key to `path` (which must not exist), readable by its owner only.
pub fn generate(path: &Path) -> Result<(), KeyFileError> {
    let err = |e: std::io::Error| KeyFileError::Write { path: path.to_path_buf(), message: e.to_string() };
    let key: zeroize::Zeroizing<[u8; 32]> = zeroize::Zeroizing::new(
        crate::crypto::random_bytes()
            .map_err(|e| KeyFileError::Write { path: path.to_path_buf(), message: e.to_string() })?,
    );
    let mut hex = zeroize::Zeroizing::new(String::with_capacity(65));
    for b in key.iter() {
        hex.push(char::from(b"0123456789abcdef"[usize::from(b >> 4)]));
        hex.push(char::from(b"0123456789abcdef"[usize::from(b & 15)]));
    }
    hex.push('\n');
    let mut f = std::fs::OpenOptions::new().write(true).create_new(true).mode(0o600).open(path).map_err(err)?;
    f.write_all(hex.as_bytes()).map_err(err)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::os::unix::fs::PermissionsExt;

    fn tmp(name: &str) -> PathBuf {
        let p = std::env::temp_dir().join(format!("twinsync-key-{}-{name}", std::process::id()));
        let _ = std::fs::remove_file(&p);
        p
    }

    #[test]
    fn a_generated_key_loads_and_an_open_one_is_refused_with_the_fix() {
        let p = tmp("gen");
        generate(&p).expect("generate");
        assert_eq!(std::fs::metadata(&p).expect("meta").mode() & 0o777, 0o600);
        load(&p).expect("loads");
        assert!(generate(&p).is_err(), "never overwrites a key");
        std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o644)).expect("chmod");
        let e = load(&p).expect_err("others can read it").to_string();
        assert!(e.contains("chmod 600") && e.contains("644"), "{e}");
        let _ = std::fs::remove_file(&p);
    }

    /// Security review (2026-12-23): the key file was checked by path and then read by path
    /// again (a link, or a file swapped in between, was read); it is now opened once, links
    /// refused, and checked on the open descriptor.
    #[test]
    fn regression_a_key_file_behind_a_link_is_refused_and_the_checks_are_on_what_is_read() {
        let real = tmp("real");
        generate(&real).expect("generate");
        let link = tmp("link");
        std::os::unix::fs::symlink(&real, &link).expect("symlink");
        let e = load(&link).expect_err("a link");
        assert!(matches!(e, KeyFileError::Link { .. }), "{e}");
        assert!(e.to_string().contains("symbolic link"), "{e}");
        assert!(load(&real).is_ok());
        // another owner (as root, chown works; otherwise the check is the same code path)
        // SAFETY: geteuid has no preconditions.
        if unsafe { libc::geteuid() } == 0 {
            std::os::unix::fs::chown(&real, Some(4242), None).expect("chown");
            let e = load(&real).expect_err("another owner");
            assert!(matches!(e, KeyFileError::NotOwner { owner: 4242, me: 0, .. }), "{e}");
            assert!(e.to_string().contains("chown 0"), "{e}");
        }
        let dir = std::env::temp_dir();
        assert!(load(&dir).is_err(), "a directory is not a key file");
        let _ = std::fs::remove_file(&link);
        let _ = std::fs::remove_file(&real);
    }

    #[test]
    fn a_malformed_key_is_refused_without_showing_it() {
        let p = tmp("bad");
        let secret = "zz".repeat(32);
        std::fs::OpenOptions::new().write(true).create_new(true).mode(0o600).open(&p).expect("create");
        std::fs::write(&p, &secret).expect("write");
        let e = load(&p).expect_err("not hex").to_string();
        assert!(e.contains("64 hexadecimal digits") && !e.contains("zz"), "{e}");
        std::fs::write(&p, "ab".repeat(31)).expect("write");
        assert!(load(&p).is_err(), "too short");
        let _ = std::fs::remove_file(&p);
        assert!(load(&p).expect_err("missing").to_string().contains("cannot read"));
    }
}
