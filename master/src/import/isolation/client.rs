//! The master side: spawn `viaduct host`, forward the participant calls, and turn a dead or
//! stuck host into an error naming the component, the FMI call, the simulation time and the signal.

use std::io::Write;
use std::os::fd::AsRawFd;
use std::path::PathBuf;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::sync::Arc;
use std::time::{Duration, Instant};

use super::protocol::{op, Reader, Writer, DONE};
use super::shm::CallBoard;
use crate::coupling::{CouplingError, Participant, ParticipantCaps, VarDesc};
use crate::import::{Causality, Fmu, StartValue, VarType};

/// Settings of one isolated component (scenario fields `call_timeout_s`, `memory_limit_mb`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HostOptions {
    /// Longest time one FMI call may take, s (none: wait for ever).
    pub call_timeout_s: Option<f64>,
    /// Address-space limit of the host process, MiB (none: no limit).
    pub memory_limit_mb: Option<f64>,
}

/// Environment variable naming the executable that provides `viaduct host` (default: the running
/// executable, which is `viaduct` itself except in tests and embeddings).
pub const HOST_EXE_VAR: &str = "VIADUCT_HOST_EXE";

pub struct HostedParticipant {
    name: String,
    fmu: Arc<Fmu>,
    caps: ParticipantCaps,
    child: Child,
    stdin: Option<ChildStdin>,
    stdout: ChildStdout,
    board: CallBoard,
    timeout: Option<Duration>,
    /// Requests not sent yet (queued calls, then the call that wants a reply).
    out: Writer,
    /// Bytes read and not consumed yet.
    rbuf: Vec<u8>,
    /// The last operation sent and the simulation time it concerns, for messages.
    last_op: u8,
    t: f64,
    /// Why the host is gone, once it is.
    dead: Option<String>,
    /// Number of monitors bound.
    monitor_count: usize,
    /// The monitors read with the last outputs; valid while no other request has been made since.
    monitors: Vec<f64>,
    monitors_fresh: bool,
}

impl HostedParticipant {
    /// Start a host for `fmu` as instance `name` and set `values` there.
    pub fn spawn(
        name: &str,
        fmu: Arc<Fmu>,
        values: &[(String, StartValue)],
        tolerance: Option<f64>,
        opts: &HostOptions,
    ) -> Result<HostedParticipant, CouplingError> {
        let fail = |message: String| CouplingError::Participant {
            participant: name.to_string(),
            message,
        };
        let exe = match std::env::var_os(HOST_EXE_VAR) {
            Some(p) => PathBuf::from(p),
            None => std::env::current_exe()
                .map_err(|e| fail(format!("cannot find the viaduct executable: {e}")))?,
        };
        let board = CallBoard::create().map_err(&fail)?;
        let mut cmd = Command::new(&exe);
        cmd.arg("host")
            .arg("--board-fd")
            .arg(board.fd().to_string())
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit());
        if let Some(mb) = opts.memory_limit_mb {
            cmd.arg("--memory-limit-mb").arg(mb.to_string());
        }
        let mut child = cmd
            .spawn()
            .map_err(|e| fail(format!("cannot start {} host: {e}", exe.display())))?;
        let stdin = child.stdin.take();
        let stdout = child.stdout.take().ok_or_else(|| fail("no pipe".into()))?;
        let mut p = HostedParticipant {
            name: name.to_string(),
            fmu: Arc::clone(&fmu),
            caps: ParticipantCaps {
                rollback: false,
                interpolate_inputs: false,
            },
            child,
            stdin,
            stdout,
            board,
            timeout: opts.call_timeout_s.map(Duration::from_secs_f64),
            out: Writer::default(),
            rbuf: Vec::with_capacity(1 << 12),
            last_op: 0,
            t: 0.0,
            dead: None,
            monitor_count: 0,
            monitors: Vec::new(),
            monitors_fresh: false,
        };
        let path = std::path::absolute(fmu.path()).unwrap_or_else(|_| fmu.path().to_path_buf());
        let w = p.out.begin(op::OPEN);
        w.str(&path.display().to_string()).str(name);
        match tolerance {
            Some(t) => w.u8(1).f64(t),
            None => w.u8(0),
        };
        w.u32(values.len() as u32);
        for (var, v) in values {
            w.str(var);
            match v {
                StartValue::Real(x) => w.u8(0).f64(*x),
                StartValue::Integer(x) => w.u8(1).u32(*x as u32),
                StartValue::Boolean(x) => w.u8(2).u8(*x as u8),
                StartValue::String(x) => w.u8(3).str(x),
            };
        }
        p.out.end();
        let reply = p.exchange(op::OPEN)?;
        let mut r = Reader::new(&reply);
        let (rollback, interp) = (r.u8(), r.u8());
        p.caps = ParticipantCaps {
            rollback: rollback.map_err(&fail)? != 0,
            interpolate_inputs: interp.map_err(&fail)? != 0,
        };
        Ok(p)
    }

    fn queue(&mut self, code: u8) -> &mut Writer {
        self.last_op = code;
        self.monitors_fresh = false;
        self.out.begin(code)
    }

    /// Send what is queued plus the request just closed, wait for its reply; the reply's payload
    /// (after the status byte) is returned.
    fn exchange(&mut self, code: u8) -> Result<Vec<u8>, CouplingError> {
        self.last_op = code;
        if let Some(why) = &self.dead {
            return Err(self.error(why.clone()));
        }
        let sent = match self.stdin.as_mut() {
            Some(s) => s.write_all(&self.out.buf),
            None => Err(std::io::ErrorKind::BrokenPipe.into()),
        };
        self.out.buf.clear();
        if sent.is_err() {
            return Err(self.host_gone());
        }
        let payload = self.read_frame()?;
        if payload.first() == Some(&DONE) {
            Ok(payload[1..].to_vec())
        } else {
            // The FMU (or the host's participant) reported an error: the host lives on, and the
            // message is the one the in-process run gives.
            let msg = Reader::new(&payload[1..])
                .str()
                .unwrap_or_else(|e| format!("unreadable error reply: {e}"));
            Err(CouplingError::Setup(msg))
        }
    }

    /// Read one reply frame, watching the host and the per-call timeout.
    fn read_frame(&mut self) -> Result<Vec<u8>, CouplingError> {
        self.fill(4)?;
        let len =
            u32::from_le_bytes([self.rbuf[0], self.rbuf[1], self.rbuf[2], self.rbuf[3]]) as usize;
        self.fill(4 + len)?;
        let payload = self.rbuf[4..4 + len].to_vec();
        self.rbuf.drain(..4 + len);
        Ok(payload)
    }

    fn fill(&mut self, need: usize) -> Result<(), CouplingError> {
        let fd = self.stdout.as_raw_fd();
        let mut started = Instant::now();
        let mut calls = self.board.read().1;
        let mut chunk = [0u8; 1 << 12];
        while self.rbuf.len() < need {
            if let Some(limit) = self.timeout {
                let mut pfd = libc::pollfd {
                    fd,
                    events: libc::POLLIN,
                    revents: 0,
                };
                let slice = limit.saturating_sub(started.elapsed()).as_millis().min(100) as i32;
                // SAFETY: one valid pollfd.
                let n = unsafe { libc::poll(&mut pfd, 1, slice.max(1)) };
                if n == 0 {
                    let (_, now) = self.board.read();
                    if now != calls {
                        // A new call started: its own time limit starts now.
                        calls = now;
                        started = Instant::now();
                    } else if started.elapsed() >= limit {
                        return Err(self.timed_out(limit));
                    }
                    continue;
                }
                if n < 0
                    && std::io::Error::last_os_error().kind() == std::io::ErrorKind::Interrupted
                {
                    continue;
                }
            }
            // SAFETY: reading into a local buffer of its length.
            let n = unsafe { libc::read(fd, chunk.as_mut_ptr() as *mut libc::c_void, chunk.len()) };
            if n > 0 {
                self.rbuf.extend_from_slice(&chunk[..n as usize]);
            } else if n < 0
                && std::io::Error::last_os_error().kind() == std::io::ErrorKind::Interrupted
            {
                continue;
            } else {
                return Err(self.host_gone());
            }
        }
        Ok(())
    }

    /// The FMI call the host is inside (from the shared board), else the last one sent.
    fn call_in_flight(&self) -> &'static str {
        match self.board.read().0 {
            0 => op::fmi_call(self.last_op),
            code => op::fmi_call(code),
        }
    }

    fn error(&self, message: String) -> CouplingError {
        CouplingError::Participant {
            participant: self.name.clone(),
            message,
        }
    }

    /// The pipe closed: the host died. Say how, and where.
    fn host_gone(&mut self) -> CouplingError {
        let call = self.call_in_flight();
        let pid = self.child.id();
        // The pipe closes as the process dies; its status follows within moments.
        let deadline = Instant::now() + Duration::from_secs(5);
        let status = loop {
            match self.child.try_wait() {
                Ok(Some(s)) => break Some(s),
                Ok(None) if Instant::now() < deadline => {
                    std::thread::sleep(Duration::from_millis(2))
                }
                _ => {
                    let _ = self.child.kill();
                    break self.child.wait().ok();
                }
            }
        };
        use std::os::unix::process::ExitStatusExt;
        let how = match status {
            Some(s) => match (s.signal(), s.code()) {
                (Some(sig), _) => format!("was killed by signal {sig} ({})", signal_name(sig)),
                (None, Some(code)) => format!("exited with status {code}"),
                _ => "ended".to_string(),
            },
            None => "vanished".to_string(),
        };
        let why = format!(
            "FMU host process {pid} {how} during {call} at t = {} s",
            self.t
        );
        self.dead = Some(why.clone());
        self.stdin = None;
        self.error(why)
    }

    fn timed_out(&mut self, limit: Duration) -> CouplingError {
        let call = self.call_in_flight();
        let pid = self.child.id();
        let _ = self.child.kill();
        let _ = self.child.wait();
        let why = format!(
            "{call} did not return within call_timeout_s = {} s at t = {} s; FMU host process {pid} \
             was killed (signal 9, SIGKILL)",
            limit.as_secs_f64(),
            self.t
        );
        self.dead = Some(why.clone());
        self.stdin = None;
        self.error(why)
    }
}

/// Conventional name of a POSIX signal.
fn signal_name(sig: i32) -> &'static str {
    match sig {
        libc::SIGSEGV => "SIGSEGV",
        libc::SIGABRT => "SIGABRT",
        libc::SIGBUS => "SIGBUS",
        libc::SIGFPE => "SIGFPE",
        libc::SIGILL => "SIGILL",
        libc::SIGKILL => "SIGKILL",
        libc::SIGTERM => "SIGTERM",
        libc::SIGINT => "SIGINT",
        libc::SIGPIPE => "SIGPIPE",
        libc::SIGTRAP => "SIGTRAP",
        libc::SIGSYS => "SIGSYS",
        libc::SIGXCPU => "SIGXCPU",
        _ => "another signal",
    }
}

impl Participant for HostedParticipant {
    fn name(&self) -> &str {
        &self.name
    }

    fn describe(&self, var: &str) -> Option<VarDesc> {
        self.fmu.variable(var).map(|v| VarDesc {
            ty: v.ty,
            causality: v.causality.clone(),
        })
    }

    fn variable_names(&self) -> Vec<String> {
        self.fmu
            .variables()
            .iter()
            .map(|v| v.name.clone())
            .collect()
    }

    fn output_names(&self) -> Vec<String> {
        self.fmu
            .variables()
            .iter()
            .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
            .map(|v| v.name.clone())
            .collect()
    }

    fn caps(&self) -> ParticipantCaps {
        self.caps
    }

    fn bind(
        &mut self,
        inputs: &[String],
        outputs: &[String],
        monitors: &[String],
    ) -> Result<(), CouplingError> {
        self.queue(op::BIND)
            .strs(inputs)
            .strs(outputs)
            .strs(monitors);
        self.out.end();
        self.monitor_count = monitors.len();
        self.exchange(op::BIND).map(|_| ())
    }

    fn enter_initialization(&mut self, t0: f64, t_end: f64) -> Result<(), CouplingError> {
        self.t = t0;
        self.queue(op::ENTER_INIT).f64(t0).f64(t_end);
        self.out.end();
        self.exchange(op::ENTER_INIT).map(|_| ())
    }

    fn exit_initialization(&mut self) -> Result<(), CouplingError> {
        self.queue(op::EXIT_INIT);
        self.out.end();
        self.exchange(op::EXIT_INIT).map(|_| ())
    }

    fn set_inputs(&mut self, values: &[f64], slopes: Option<&[f64]>) -> Result<(), CouplingError> {
        let w = self.queue(op::SET_INPUTS);
        w.f64s(values);
        match slopes {
            Some(s) => w.u8(1).f64s(s),
            None => w.u8(0),
        };
        self.out.end();
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, can_roll_back: bool) -> Result<(), CouplingError> {
        self.t = t;
        self.queue(op::DO_STEP)
            .f64(t)
            .f64(h)
            .u8(can_roll_back as u8);
        self.out.end();
        Ok(())
    }

    fn get_outputs(&mut self, out: &mut [f64]) -> Result<(), CouplingError> {
        if self.monitor_count == 0 {
            self.queue(op::GET_OUTPUTS);
            self.out.end();
            let reply = self.exchange(op::GET_OUTPUTS)?;
            return Reader::new(&reply)
                .f64s_into(out)
                .map_err(|e| self.error(e));
        }
        self.queue(op::GET_OUTPUTS_AND_MONITORS);
        self.out.end();
        let reply = self.exchange(op::GET_OUTPUTS_AND_MONITORS)?;
        let mut r = Reader::new(&reply);
        r.f64s_into(out).map_err(|e| self.error(e))?;
        self.monitors.resize(self.monitor_count, 0.0);
        let read = r.u8().map_err(|e| self.error(e))? == 1;
        if read {
            r.f64s_into(&mut self.monitors).map_err(|e| self.error(e))?;
        }
        self.monitors_fresh = read;
        Ok(())
    }

    fn get_monitors(&mut self, out: &mut [f64]) -> Result<(), CouplingError> {
        if self.monitors_fresh && out.len() == self.monitors.len() {
            // Read with the outputs, and nothing was asked of the FMU since: the same values.
            out.copy_from_slice(&self.monitors);
            return Ok(());
        }
        self.queue(op::GET_MONITORS);
        self.out.end();
        let reply = self.exchange(op::GET_MONITORS)?;
        Reader::new(&reply)
            .f64s_into(out)
            .map_err(|e| self.error(e))
    }

    fn save_state(&mut self) -> Result<(), CouplingError> {
        self.queue(op::SAVE_STATE);
        self.out.end();
        Ok(())
    }

    fn restore_state(&mut self) -> Result<(), CouplingError> {
        self.queue(op::RESTORE_STATE);
        self.out.end();
        Ok(())
    }

    fn terminate(&mut self) -> Result<(), CouplingError> {
        self.queue(op::TERMINATE);
        self.out.end();
        self.exchange(op::TERMINATE).map(|_| ())
    }

    fn serialize_state(&mut self, out: &mut Vec<u8>) -> Result<(), CouplingError> {
        self.queue(op::SERIALIZE);
        self.out.end();
        let reply = self.exchange(op::SERIALIZE)?;
        let bytes = Reader::new(&reply).bytes().map_err(|e| self.error(e))?;
        out.clear();
        out.extend_from_slice(bytes);
        Ok(())
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<(), CouplingError> {
        self.queue(op::DESERIALIZE).bytes(bytes);
        self.out.end();
        self.exchange(op::DESERIALIZE).map(|_| ())
    }
}

impl Drop for HostedParticipant {
    fn drop(&mut self) {
        // Closing the pipe tells the host to free its FMU and exit; one that does not is killed.
        self.stdin = None;
        let deadline = Instant::now() + Duration::from_secs(2);
        loop {
            match self.child.try_wait() {
                Ok(Some(_)) => return,
                Ok(None) if Instant::now() < deadline => {
                    std::thread::sleep(Duration::from_millis(1))
                }
                _ => {
                    let _ = self.child.kill();
                    let _ = self.child.wait();
                    return;
                }
            }
        }
    }
}
