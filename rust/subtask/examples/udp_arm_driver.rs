//! udp_arm_driver in Rust: the example arm's driver (examples/udp_arm) on the plant node kit
//! (`subtask::run_plant_node`), as udp_arm_driver.c is in C. It speaks the protocol of
//! examples/udp_arm/udp_arm_protocol.h to udp_arm_device on 127.0.0.1:$SUBTASK_UDP_ARM_PORT;
//! `subtask run --plant target/release/examples/udp_arm_driver` runs it as the plant.
use std::io::ErrorKind;
use std::net::UdpSocket;
use std::time::{Duration, Instant};

use subtask::{run_plant_node, Device};

// udp_arm_protocol.h: host byte order, the fields in this order, no padding.
const STATE_MAGIC: u32 = 0x5354_4154; // "STAT"
const COMMAND_MAGIC: u32 = 0x434d_4e44; // "CMND"
const MAX_JOINTS: usize = 16;
const STATE_BYTES: usize = 24 + 2 * 8 * MAX_JOINTS; // magic, joints, seq, braked, reserved, q, qd
const COMMAND_BYTES: usize = 24 + 8 * MAX_JOINTS; // magic, joints, seq, brake, reserved, tau

struct UdpArm {
    socket: UdpSocket,
    newest: u64, // the newest state's sequence number; 0 before the first
    sent: u64,
}

fn u32_at(b: &[u8], at: usize) -> u32 {
    u32::from_ne_bytes(b[at..at + 4].try_into().expect("4 bytes"))
}
fn u64_at(b: &[u8], at: usize) -> u64 {
    u64::from_ne_bytes(b[at..at + 8].try_into().expect("8 bytes"))
}
fn f64_at(b: &[u8], at: usize) -> f64 {
    f64::from_ne_bytes(b[at..at + 8].try_into().expect("8 bytes"))
}

impl UdpArm {
    fn send(&mut self, joints: usize, tau: Option<&[f64]>) {
        let mut c = [0u8; COMMAND_BYTES];
        self.sent += 1;
        c[0..4].copy_from_slice(&COMMAND_MAGIC.to_ne_bytes());
        c[4..8].copy_from_slice(&(joints as u32).to_ne_bytes());
        c[8..16].copy_from_slice(&self.sent.to_ne_bytes());
        c[16..20].copy_from_slice(&(tau.is_none() as u32).to_ne_bytes());
        for (i, t) in tau.unwrap_or(&[]).iter().enumerate() {
            c[24 + 8 * i..32 + 8 * i].copy_from_slice(&t.to_ne_bytes());
        }
        let _ = self.socket.send(&c); // a lost datagram is the protocol's to survive
    }

    /// The newest state queued now, if any newer than the last one taken.
    fn newest_state(&mut self, q: &mut [f64], qd: &mut [f64]) -> bool {
        let mut got = false;
        let mut b = [0u8; STATE_BYTES];
        while let Ok(n) = self.socket.recv(&mut b) {
            let seq = u64_at(&b, 8);
            if n == STATE_BYTES && u32_at(&b, 0) == STATE_MAGIC && u32_at(&b, 4) as usize == q.len() && seq > self.newest {
                self.newest = seq;
                for i in 0..q.len() {
                    q[i] = f64_at(&b, 24 + 8 * i);
                    qd[i] = f64_at(&b, 24 + 8 * (MAX_JOINTS + i));
                }
                got = true;
            }
        }
        got
    }
}

impl Device for UdpArm {
    fn wait_cycle(&mut self, timeout: Duration, q: &mut [f64], qd: &mut [f64]) -> bool {
        if q.len() > MAX_JOINTS {
            eprintln!("udp_arm_driver: the udp arm carries at most {} joints, the robot has {}", MAX_JOINTS, q.len());
            return false;
        }
        let deadline = Instant::now() + timeout;
        let mut asked: Option<Instant> = None;
        loop {
            if self.socket.set_nonblocking(true).is_ok() && self.newest_state(q, qd) {
                return true;
            }
            let now = Instant::now();
            if now >= deadline {
                return false;
            }
            if self.newest == 0 && asked.map_or(true, |a| now - a >= Duration::from_millis(50)) {
                self.send(0, None); // tells the device where we are, with a brake
                asked = Some(now);
            }
            // Blocks for the next datagram, up to the deadline (1 ms at most, then asks again).
            let wait = (deadline - now).min(Duration::from_millis(1)).max(Duration::from_micros(1));
            let mut peek = [0u8; 1];
            if self.socket.set_nonblocking(false).is_ok() && self.socket.set_read_timeout(Some(wait)).is_ok() {
                match self.socket.peek(&mut peek) {
                    Ok(_) => {}
                    Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => {}
                    Err(_) => return false,
                }
            }
        }
    }

    fn command(&mut self, tau: Option<&[f64]>) {
        self.send(tau.map_or(0, |t| t.len()), tau); // a brake needs no torques
    }
}

fn main() {
    let port: u16 = match std::env::var("SUBTASK_UDP_ARM_PORT").ok().and_then(|p| p.parse().ok()) {
        Some(p) if p > 0 => p,
        _ => {
            eprintln!("udp_arm_driver: SUBTASK_UDP_ARM_PORT must name the udp_arm_device's port on 127.0.0.1");
            std::process::exit(2);
        }
    };
    let socket = match UdpSocket::bind("127.0.0.1:0").and_then(|s| s.connect(("127.0.0.1", port)).map(|_| s)) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("udp_arm_driver: {}", e);
            std::process::exit(1);
        }
    };
    let mut arm = UdpArm { socket, newest: 0, sent: 0 };
    let args: Vec<String> = std::env::args().collect();
    std::process::exit(run_plant_node(&args, "the udp arm (Rust driver)", &mut arm));
}
