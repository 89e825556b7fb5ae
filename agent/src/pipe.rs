//! Standard output closed by its reader (`agent eval … | head`): the process ends as other Unix
//! tools do, without a panic. Rust starts programs with SIGPIPE ignored, so a write to a closed
//! pipe is an error that `println!` turns into a panic; this puts SIGPIPE back to its default.
//! Only for processes with no socket a peer could close (the agent's are iceoryx2 services).

/// SIGPIPE to its default action: a write to a closed pipe ends the process quietly.
pub fn end_quietly_when_the_reader_goes() {
    // SAFETY: signal(2) with SIG_DFL for SIGPIPE, before any thread of ours writes.
    unsafe { libc::signal(libc::SIGPIPE, libc::SIG_DFL) };
}

#[cfg(test)]
mod tests {
    use std::io::Read;
    use std::process::{Command, Stdio};

    /// A child writing forever into a pipe whose reader left ends by SIGPIPE, not by a panic.
    #[test]
    fn a_closed_reader_ends_the_writer_by_sigpipe_not_a_panic() {
        let exe = std::env::current_exe().expect("test binary");
        let mut child = Command::new(exe)
            .args(["--exact", "pipe::tests::writer", "--ignored", "--nocapture", "--test-threads=1"])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawn the writer");
        let mut out = child.stdout.take().expect("stdout");
        let mut first = [0u8; 4096];
        out.read_exact(&mut first).expect("the writer writes");
        drop(out);
        let status = child.wait().expect("the writer ends");
        let mut err = String::new();
        child.stderr.take().expect("stderr").read_to_string(&mut err).expect("stderr");
        use std::os::unix::process::ExitStatusExt;
        assert_eq!(status.signal(), Some(libc::SIGPIPE), "{status:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }

    #[test]
    #[ignore = "run by a_closed_reader_ends_the_writer_by_sigpipe_not_a_panic"]
    fn writer() {
        super::end_quietly_when_the_reader_goes();
        loop {
            println!("a line of a table nobody reads to its end");
        }
    }
}
