//! The one monotonic clock of twinsync: `CLOCK_MONOTONIC`, the clock the robot's frames, the
//! links' timestamps and every process's deadlines are read on (one host's processes compare
//! their times directly; recordings convert to wall time once, at the edge).

/// Reads `CLOCK_MONOTONIC` in ns. Allocation-free and, through the vDSO, without a syscall.
pub fn monotonic_ns() -> u64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: `ts` is a valid, writable timespec.
    unsafe { libc::clock_gettime(libc::CLOCK_MONOTONIC, &mut ts) };
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}
