//! Who is listening on a TCP port: the SUMO this client started, or another process.
//!
//! A port chosen free can be taken by another simulation's SUMO before ours binds it; ours
//! then exits with "Address already in use", but until it has, connecting to the port would
//! reach the other SUMO: its own client would find it gone, and this one would drive someone
//! else's simulation. So the client connects only once the listener is its own child's.

/// Who holds the socket listening on a port.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Listener {
    /// Nobody listens on it (yet).
    Nobody,
    /// The process asked about.
    Ours,
    /// Some other process.
    Other,
    /// This system cannot tell (no /proc): assumed ours, as before the check existed.
    Unknown,
}

/// Who listens on TCP `port` (IPv4 or IPv6, any address): process `pid` or another.
#[cfg(target_os = "linux")]
pub fn on_port(port: u16, pid: u32) -> Listener {
    use procfs::net::TcpState;
    let (Ok(v4), Ok(v6)) = (procfs::net::tcp(), procfs::net::tcp6()) else {
        return Listener::Unknown;
    };
    let listening: Vec<u64> = v4
        .into_iter()
        .chain(v6)
        .filter(|e| e.state == TcpState::Listen && e.local_address.port() == port)
        .map(|e| e.inode)
        .collect();
    if listening.is_empty() {
        return Listener::Nobody;
    }
    let Ok(fds) = i32::try_from(pid)
        .map_err(|_| ())
        .and_then(|pid| procfs::process::Process::new(pid).map_err(|_| ()))
        .and_then(|process| process.fd().map_err(|_| ()))
    else {
        // The process is gone (it exited, e.g. because the port was taken).
        return Listener::Other;
    };
    let ours = fds.flatten().any(|fd| {
        matches!(fd.target, procfs::process::FDTarget::Socket(inode) if listening.contains(&inode))
    });
    if ours {
        Listener::Ours
    } else {
        Listener::Other
    }
}

#[cfg(not(target_os = "linux"))]
pub fn on_port(_port: u16, _pid: u32) -> Listener {
    Listener::Unknown
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    #[test]
    fn a_port_is_ours_only_while_this_process_listens_on_it() {
        let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
        let port = listener.local_addr().unwrap().port();
        assert_eq!(on_port(port, std::process::id()), Listener::Ours);
        // PID 1 is not this process, and does not hold our socket.
        assert_eq!(on_port(port, 1), Listener::Other);
        drop(listener);
        assert_eq!(on_port(port, std::process::id()), Listener::Nobody);
    }
}
