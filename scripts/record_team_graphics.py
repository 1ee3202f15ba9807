#!/usr/bin/env python3
"""Records how a server on 127.0.0.1:PORT handles team graphics (rcssserver 19's online coach
`team_graphic` and its relay to monitors), as JSON in OUT:

  replies   [command, [the coach's replies]] for a list of edge cases
  early     the tile messages of a text (v5) monitor and of a JSON (-1) monitor connected from
            the start, sorted (when a tile arrives depends on the step it was accepted in)
  late      per step, the tile messages of a v5 monitor that connects once 40 more tiles of
            both teams are in (32 a step before the kick-off, left first, descending)
  after     the same for a monitor that connects after the kick-off (8 a step)

Used by tests/app/real_server_e2e_test.cpp on the real rcssserver and on `gliders server`
(server::synch_mode=false, the default). Python 3 standard library only.
usage: record_team_graphics.py PORT OUT"""
import json
import socket
import sys
import threading
import time

PORT = int(sys.argv[1])
OUT = sys.argv[2]
HOST = "127.0.0.1"
ROWS = " ".join(['"abababab"'] * 8)


def tile(colour="#ff0000"):
    return '"8 8 2 1" "a c %s" "b c #0000ff" %s' % (colour, ROWS)


def udp():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
    s.bind((HOST, 0))
    s.settimeout(0.05)
    return s


class Monitor:
    """A monitor read on its own thread: (is_show, text) in arrival order."""

    def __init__(self, version):
        self.sock = udp()
        self.items = []
        self.addr = None
        self.running = True
        self.sock.sendto(b"(dispinit version %d)\0" % version, (HOST, PORT))
        self.thread = threading.Thread(target=self.run)
        self.thread.start()

    def run(self):
        while self.running:
            try:
                data, self.addr = self.sock.recvfrom(65536)
            except socket.timeout:
                continue
            text = data.rstrip(b"\0").decode("latin-1")
            self.items.append((text.startswith("(show ") or text.startswith('{"show"'), text))

    def stop(self):
        self.running = False
        self.thread.join()

    def tiles(self):
        return [t for s, t in self.items if "team_graphic" in t and not s]

    def tiles_per_step(self):
        """The tile messages after each show, for the shows that were followed by some."""
        steps, cur = [], None
        for is_show, text in self.items:
            if is_show:
                if cur:
                    steps.append(cur)
                cur = []
            elif cur is not None and "team_graphic" in text:
                cur.append(normalise_time(text))
        if cur:
            steps.append(cur)
        return steps


def normalise_time(text):
    # "(msg 123 1 ..." -> "(msg T 1 ...": the cycle depends on when the kick-off came.
    if text.startswith("(msg "):
        return "(msg T" + text[text.index(" ", 5):]
    return text


def drain(sock, seconds):
    out, end = [], time.time() + seconds
    while time.time() < end:
        try:
            data, addr = sock.recvfrom(65536)
        except socket.timeout:
            continue
        out.append((data.rstrip(b"\0").decode("latin-1"), addr))
    return out


def client(text, port):
    s = udp()
    s.sendto(text.encode() + b"\0", (HOST, port))
    got = drain(s, 0.4)
    return s, (got[0][1] if got else (HOST, port))


CASES = [
    "(team_graphic (3 4 %s))" % tile(),
    "(team_graphic (40 4 %s))" % tile(),
    "(team_graphic (-1 2 %s))" % tile(),
    "(team_graphic (4294967297 1 %s))" % tile(),
    "(team_graphic (1 1 \"4 8 2 1\" \"a c #f00\" \"b c #00f\" %s))" % " ".join(['"abab"'] * 8),
    "(team_graphic (1 1 \"8 8 2 1\" \"a c #000000\"))",
    "(team_graphic (5 5 %s \"extra\"))" % tile(),
    "(team_graphic (6 6 \"  8  8 2 +1 \" \"a c #ff0000\" \"b c #0000ff\" %s))" % ROWS,
    "(team_graphic (3 4 %s))" % tile("#00ff00"),
    "(team_graphic)",
    "(team_graphic 1 2)",
    "(team_graphic (7 7 \"8 8 2 1 0 0\" \"a c #ff0000\" \"b c #0000ff\" %s))" % ROWS,
    "(team_graphic (2 2 \"8 8 2 1\" \"a\tc #ff0000\" \"b c #0000ff\" \"ab\tbabab\" %s))" % " ".join(['"abababab"'] * 7),
    "(team_graphic (8 0 \"8 8 2 1\" \"a c #ff0000\" \"b c #0000ff\" %s)" % ROWS,
    "(team_graphic (9 0 \"8 8 2 1\" \"\" \"b c #0000ff\" %s))" % ROWS,
    "(team_graphic (10 0 \"8 8 0 1\" %s))" % ROWS,
    "(team_graphic (11 0 \"8 8 -2 1\" %s))" % ROWS,
    "(team_graphic (11 1 \"-8 8 2 1\" \"a c #f00\" \"b c #00f\" %s))" % ROWS,
    # Not "8 -8 2 1": 1 + NCOLORS + H < 0 aborts rcssserver 19 (std::length_error, vector::reserve).
    "(team_graphic(12 0 %s))" % tile(),
    "(team_graphic (14 0%s))" % tile(),
    "(team_graphic (15 0 a %s))" % tile(),
    "(team_graphic (16 0 \"8 8 2 1\" \"a c #ff0000\" \"b c #0000ff\" \"abababab\" \"abababab\"))",
    "(team_graphic (17 1 %s) junk)" % tile(),
    "(team_graphic (18 1 \"8 8 2 1\" \"a c \\\"x\" \"b c #0000ff\" %s))" % ROWS,
    "(team_graphic (19 1 \"8 8 1 2\" \"a. c #ff0000\" %s))" % " ".join(['"a.a.a.a.a.a.a.a."'] * 8),
]


def main():
    early_text, early_json = Monitor(5), Monitor(-1)
    monitors = [early_text, early_json]
    try:
        _pl, _ = client("(init TL (version 18))", PORT)
        _pr, _ = client("(init TR (version 18))", PORT)
        coach_l, addr_l = client("(init TL (version 18))", PORT + 2)
        coach_r, addr_r = client("(init TR (version 18))", PORT + 2)
        replies = []
        for c in CASES:
            coach_l.sendto(c.encode("latin-1") + b"\0", addr_l)
            got = [t for t, _ in drain(coach_l, 0.25) if not t.startswith("(see_global")]
            replies.append([c, got])
        for i in range(20):
            coach_l.sendto(("(team_graphic (%d 3 %s))" % (i, tile())).encode() + b"\0", addr_l)
            coach_r.sendto(("(team_graphic (%d 3 %s))" % (i, tile("#00ff00"))).encode() + b"\0", addr_r)
        time.sleep(0.6)
        late = Monitor(5)
        monitors.append(late)
        time.sleep(0.8)
        early_text.sock.sendto(b"(dispstart)\0", early_text.addr)
        time.sleep(0.5)
        coach_l.sendto(("(team_graphic (9 5 %s))" % tile()).encode() + b"\0", addr_l)
        replies.append(["after the kick-off", [t for t, _ in drain(coach_l, 0.3) if t.startswith("(warning")]])
        after = Monitor(5)
        monitors.append(after)
        time.sleep(1.5)
    finally:
        for m in monitors:
            m.stop()
    with open(OUT, "w") as f:
        json.dump({"replies": replies,
                   "early": {"text": sorted(early_text.tiles()), "json": sorted(early_json.tiles())},
                   "late": late.tiles_per_step(), "after": after.tiles_per_step()}, f, indent=1)


main()
