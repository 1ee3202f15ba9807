#!/usr/bin/env python3
"""Records what a server sends binary monitors (protocol 1: "(dispinit)", 2: "(dispinit version 2)")
in one fixed scene before the kick-off, for tests/data/binary-monitor and the e2e test.

Usage: scripts/record_binary_monitor.py PORT OUT
The server on PORT (players; PORT+2 online coach unused) must have been started with
player::random_seed=42 and no logs. Scene: A's goalie moved to (-50, 0), A 2 to (-10, 5),
B 1 to (-20, -7) in its own frame with (change_view wide high); then a v1 monitor, then a v2 monitor, each keeping
its first datagrams (v2: the parameter records and shows) and the board reply to a malformed
command "(dispfoul 1 2)". OUT: each datagram as a 1-byte protocol, a 4-byte big-endian length and
the bytes (stdlib only; the NUL-free binary records as sent)."""
import socket
import sys
import time


def client(port):
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    s.settimeout(0.02)
    return [s, ("127.0.0.1", port)]


def send(c, text):
    c[0].sendto(text.encode() + b"\0", c[1])


def receive(c, ms):
    out, end = [], time.time() + ms / 1000.0
    while time.time() < end:
        try:
            data, addr = c[0].recvfrom(100000)
        except socket.timeout:
            continue
        c[1] = addr
        out.append(data)
    return out


def main():
    port, out = int(sys.argv[1]), sys.argv[2]
    scene = [("(init A (version 19) (goalie))", "(move -50 0)"), ("(init A (version 19))", "(move -10 5)"),
             ("(init B (version 19))", "(move -20 -7)(change_view wide high)")]
    players = []
    for init, cmd in scene:
        p = client(port)
        send(p, init)
        receive(p, 200)
        send(p, cmd)
        players.append(p)
    receive(players[0], 300)
    records = []
    for proto, init in ((1, "(dispinit)"), (2, "(dispinit version 2)")):
        m = client(port)
        send(m, init)
        got = receive(m, 350)
        send(m, "(dispfoul 1 2)")
        got += receive(m, 250)
        records += [(proto, d) for d in got]
    with open(out, "wb") as f:
        for proto, d in records:
            f.write(bytes([proto]) + len(d).to_bytes(4, "big") + d)
    print(len(records), "datagrams")


if __name__ == "__main__":
    main()
