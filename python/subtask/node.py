"""What a DDS node written in Python needs besides Participant: the C++ nodes' command line
(--config CONFIG, --session, --set key.path=value) and their lockstep rule for taking step
samples."""
import argparse
import json
import sys
import time

from ._core import PeersNotFound

EXIT_NO_PEERS = 4  # the C++ nodes' exit code for peers not found at start-up (nothing has moved)


class PeerError(RuntimeError):
    """A peer fell silent or lost samples; the message names the peer and the topic."""


def run(main, name):
    """Calls main() and ends the process as the C++ nodes end: an error's message on stderr as
    "NAME: ...", with exit code 4 (EXIT_NO_PEERS) for PeersNotFound, so that `subtask run`
    starts its own nodes again, and 1 for any other RuntimeError or ValueError."""
    try:
        main()
    except PeersNotFound as e:
        print(f"{name}: {e}", file=sys.stderr)
        sys.exit(EXIT_NO_PEERS)
    except (RuntimeError, ValueError) as e:
        sys.exit(f"{name}: {e}")


def parse_args(description, argv=None):
    """--config CONFIG, --session NAME and --set key.path=value (repeatable; the value is JSON if it
    parses, else a string, as for the C++ nodes). Returns the namespace, with .set as a dict
    for Participant(set=...) and simulate(set=...)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--config", required=True, metavar="CONFIG", help="run config (JSON)")
    parser.add_argument("--session", default=None, help="the run's DDS session, as `subtask run --session`")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="config override")
    args = parser.parse_args(argv)
    overrides = {}
    for assignment in args.set:
        key, eq, text = assignment.partition("=")
        if not eq or not key:
            parser.error(f"--set '{assignment}': expected key.path=value")
        try:
            overrides[key] = json.loads(text)
        except ValueError:
            overrides[key] = text
    args.set = overrides
    return args


def take_step(reader, k, peer, timeout=None, on_older=None, ask_again=None, resend_period=0.02):
    """The sample of step k from `reader`, as the C++ nodes take it: older samples are passed
    over (each handed to `on_older` first, if given), a newer one means samples were lost,
    silence past `timeout` [s] (None: the config's dds.peer_timeout) raises PeerError naming
    `peer`. The lockstep's repair (docs/topics.md): a controller answers a repeated state with
    the torque it sent for it (`on_older`); a plant sends state k again while torque k is
    missing (`ask_again`, called every `resend_period` [s], Participant.run["resend_period"];
    it needs a `timeout`, Participant.run["peer_timeout"])."""
    if ask_again and timeout is None:
        raise ValueError("take_step: ask_again needs a timeout (Participant.run['peer_timeout'])")
    give_up = None if timeout is None else time.monotonic() + timeout
    while True:
        wait = resend_period if ask_again else timeout
        if give_up is not None:
            wait = max(0.0, min(wait, give_up - time.monotonic()))
        sample = reader.take(wait)
        if sample is None:
            if ask_again and time.monotonic() < give_up:
                ask_again()
                continue
            raise PeerError(f"{peer} sent no {reader.topic} for step {k} in time")
        if sample["k"] == k:
            return sample
        if sample["k"] > k:
            raise PeerError(f"{reader.topic} {sample['k']} arrived while step {k} was expected: samples were lost")
        if on_older:
            on_older(sample)
