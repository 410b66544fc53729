#!/usr/bin/python3
"""udp_arm_driver.py: the example arm's driver in Python, on the plant node kit
(subtask.run_plant_node), as udp_arm_driver.c is in C. It speaks the protocol of
udp_arm_protocol.h to udp_arm_device on 127.0.0.1:$SUBTASK_UDP_ARM_PORT;
`subtask run --plant examples/udp_arm/udp_arm_driver.py` runs it as the plant (with the
subtask package on PYTHONPATH, e.g. build/python)."""
import os
import select
import socket
import struct
import sys
import time

import subtask

# udp_arm_protocol.h: host byte order, these fields in this order, no padding.
MAX_JOINTS = 16
STATE = struct.Struct(f"=IIQII{MAX_JOINTS}d{MAX_JOINTS}d")  # magic, joints, seq, braked, reserved, q, qd
COMMAND = struct.Struct(f"=IIQII{MAX_JOINTS}d")             # magic, joints, seq, brake, reserved, tau
STATE_MAGIC, COMMAND_MAGIC = 0x53544154, 0x434D4E44         # "STAT", "CMND"


class UdpArm:
    def __init__(self, port):
        self.socket = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.socket.connect(("127.0.0.1", port))
        self.socket.setblocking(False)
        self.newest = 0  # the newest state's sequence number; 0 before the first
        self.sent = 0

    def send(self, tau):
        self.sent += 1
        values = list(tau) if tau is not None else []
        # a brake needs no torques; a lost datagram is the protocol's to survive
        self.socket.send(COMMAND.pack(COMMAND_MAGIC, len(values), self.sent, tau is None, 0,
                                      *(values + [0.0] * (MAX_JOINTS - len(values)))))

    def newest_state(self):
        state = None
        while True:
            try:
                data = self.socket.recv(STATE.size)
            except BlockingIOError:
                return state
            if len(data) != STATE.size:
                continue
            magic, joints, seq, _, _, *values = STATE.unpack(data)
            if magic == STATE_MAGIC and 0 < joints <= MAX_JOINTS and seq > self.newest:
                self.newest = seq
                state = (values[:joints], values[MAX_JOINTS:MAX_JOINTS + joints])

    def wait_cycle(self, timeout_s):
        deadline = time.monotonic() + timeout_s
        asked = None
        while True:
            state = self.newest_state()
            if state is not None:
                return state
            now = time.monotonic()
            if now >= deadline:
                return None
            if self.newest == 0 and (asked is None or now - asked >= 0.05):
                self.send(None)  # tells the device where we are, with a brake
                asked = now
            select.select([self.socket], [], [], min(deadline - now, 0.05))

    def command(self, tau):
        self.send(tau)


def main():
    try:
        port = int(os.environ["SUBTASK_UDP_ARM_PORT"])
        assert 0 < port < 65536
    except (KeyError, ValueError, AssertionError):
        print("udp_arm_driver.py: SUBTASK_UDP_ARM_PORT must name the udp_arm_device's port on 127.0.0.1",
              file=sys.stderr)
        return 2
    return subtask.run_plant_node(sys.argv, UdpArm(port), "the udp arm (Python driver)")


if __name__ == "__main__":
    sys.exit(main())
