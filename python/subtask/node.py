"""What a DDS node written in Python needs besides Participant: the C++ nodes' command line
(CONFIG, --session, --set key.path=value) and their lockstep rule for taking step samples."""
import argparse
import json


class PeerError(RuntimeError):
    """A peer fell silent or lost samples; the message names the peer and the topic."""


def parse_args(description, argv=None):
    """CONFIG, --session NAME and --set key.path=value (repeatable; the value is JSON if it
    parses, else a string, as for the C++ nodes). Returns the namespace, with .set as a dict
    for Participant(set=...) and simulate(set=...)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("config", help="run config (JSON)")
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


def take_step(reader, k, peer, timeout=None):
    """The sample of step k from `reader`, as the C++ nodes take it: older samples are passed
    over, a newer one means samples were lost, silence past `timeout` [s] (None: the config's
    dds.peer_timeout) raises PeerError naming `peer`."""
    while True:
        sample = reader.take(timeout)
        if sample is None:
            raise PeerError(f"{peer} sent no {reader.topic} for step {k} in time")
        if sample["k"] == k:
            return sample
        if sample["k"] > k:
            raise PeerError(f"{reader.topic} {sample['k']} arrived while step {k} was expected: samples were lost")
