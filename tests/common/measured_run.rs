//! One spektral process run to its end with its resource usage (`tests/safety.rs`,
//! `tests/hostile.rs`): the guards against runaway work bound the child's CPU time, read
//! with `wait4`.

use std::process::{Command, Stdio};
use std::time::Duration;

pub struct Run {
    pub code: Option<i32>,
    pub stderr: String,
    /// The child's CPU time (user + system). The guards against runaway work bound this,
    /// not the wall clock: other processes on the machine stretch the wall clock of an
    /// honest run, but not the work it does.
    pub cpu: Duration,
}

/// Runs `cmd` to its end, its stderr read while it runs, and reaps it with `wait4` to
/// read its resource usage.
pub fn run(mut cmd: Command) -> Run {
    use std::io::Read;
    let mut child = cmd
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut pipe = child.stderr.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut text = Vec::new();
        pipe.read_to_end(&mut text).unwrap();
        text
    });
    let mut status = 0;
    // SAFETY: an all-zero rusage is a valid value, and wait4 writes only these two.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = child.id() as libc::pid_t;
    // SAFETY: `pid` is this process's own unreaped child; `std` never waits on it after
    // this (a `Child` dropped does not wait).
    let reaped = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    assert_eq!(reaped, pid, "wait4: {}", std::io::Error::last_os_error());
    let time = |t: libc::timeval| {
        Duration::from_secs(t.tv_sec as u64) + Duration::from_micros(t.tv_usec as u64)
    };
    Run {
        code: libc::WIFEXITED(status).then(|| libc::WEXITSTATUS(status)),
        stderr: String::from_utf8_lossy(&reader.join().unwrap()).into_owned(),
        cpu: time(usage.ru_utime) + time(usage.ru_stime),
    }
}
