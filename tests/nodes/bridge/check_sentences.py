#!/usr/bin/python3
"""Validates holdwatch's IEC 61162-450 datagrams with Debian's pynmea2 (python3-nmea2).

Input: a file with one datagram per line, hex-encoded. For each datagram: the "UdPbC\\0"
header, every tag block's checksum and parameters (pynmea2 does not parse tag blocks, so they
are checked here), then every sentence with pynmea2.parse(check=True) (checksum required) into
the ALF/ALC/ALR/ARC/HBT classes defined below, with field-level checks. Prints "OK <n>" with the
number of sentences, or the first failure, and exits non-zero on any failure.
Run with --self-test to see that a corrupted checksum is caught.
"""
import re
import sys
from functools import reduce

import pynmea2


class ALF(pynmea2.TalkerSentence):
    fields = (("Total", "total"), ("Number", "number"), ("Sequence", "seq"), ("Time", "time"),
              ("Category", "category"), ("Priority", "priority"), ("State", "state"),
              ("Manufacturer", "mfr"), ("Alert id", "alert_id"), ("Instance", "instance"),
              ("Revision", "revision"), ("Escalation", "escalation"), ("Text", "text"))


class ALC(pynmea2.TalkerSentence):
    fields = (("Total", "total"), ("Number", "number"), ("Sequence", "seq"), ("Entries", "entries"))


class ALR(pynmea2.TalkerSentence):
    fields = (("Time", "time"), ("Number", "alarm"), ("Condition", "condition"),
              ("Acknowledged", "ack"), ("Text", "text"))


class ARC(pynmea2.TalkerSentence):
    fields = (("Time", "time"), ("Manufacturer", "mfr"), ("Alert id", "alert_id"),
              ("Instance", "instance"), ("Command", "command"))


class HBT(pynmea2.TalkerSentence):
    fields = (("Interval", "interval"), ("Status", "status"), ("Sequence", "seq"))


TIME = re.compile(r"^\d{6}\.\d{2}$")


def xor(s):
    return reduce(lambda a, c: a ^ ord(c), s, 0)


def check_tag_block(tb):
    inner, cs = tb.rsplit("*", 1)
    if int(cs, 16) != xor(inner):
        raise ValueError("tag block checksum %s != %02X in %r" % (cs, xor(inner), tb))
    params = dict(p.split(":", 1) for p in inner.split(","))
    if not re.match(r"^[A-Z0-9]{2}\d{4}$", params.get("s", "")):
        raise ValueError("tag block without a valid s: source: %r" % tb)
    if not 1 <= int(params["n"]) <= 999:
        raise ValueError("n: out of range in %r" % tb)
    int(params["c"])
    return params


def check_sentence(line):
    if len(line) + 2 > 82:
        raise ValueError("longer than 82 characters: %r" % line)
    msg = pynmea2.parse(line, check=True)
    t = msg.sentence_type
    if t == "ALF":
        assert msg.total in ("1", "2") and 1 <= int(msg.number) <= int(msg.total), line
        assert 0 <= int(msg.seq) <= 9, line
        if msg.number == "1":
            assert TIME.match(msg.time), line
            assert msg.category in "ABC" and len(msg.category) == 1, line
            assert msg.priority in "EAWC" and len(msg.priority) == 1, line
            assert msg.state in "VSAOUN" and len(msg.state) == 1, line
        else:
            assert msg.time == msg.category == msg.priority == msg.state == "", line
        assert 3 <= len(msg.alert_id) <= 7, line
        assert 1 <= int(msg.revision) <= 99 and 0 <= int(msg.escalation) <= 9, line
    elif t == "ALC":
        n = int(msg.entries)
        assert len(msg.data) == 4 + 4 * n, line
        for i in range(n):
            mfr, alert_id, instance, revision = msg.data[4 + 4 * i: 8 + 4 * i]
            assert 1 <= int(revision) <= 99, line
    elif t == "ALR":
        assert TIME.match(msg.time) and len(msg.alarm) == 3, line
        assert msg.condition in ("A", "V") and msg.ack in ("A", "V"), line
    elif t == "ARC":
        assert TIME.match(msg.time) and msg.command in ("A", "Q", "O", "S"), line
    elif t == "HBT":
        assert float(msg.interval) > 0 and msg.status in ("A", "V") and 0 <= int(msg.seq) <= 9, line
    else:
        raise ValueError("unexpected sentence type %s" % t)
    return t


def check_datagram(raw):
    if not raw.startswith(b"UdPbC\0"):
        raise ValueError("missing UdPbC header")
    text = raw[6:].decode("ascii")
    if not text.endswith("\r\n"):
        raise ValueError("datagram does not end with CRLF")
    types = []
    for line in text[:-2].split("\r\n"):
        m = re.match(r"^\\([^\\]*)\\(.*)$", line)
        if not m:
            raise ValueError("line without tag block: %r" % line)
        check_tag_block(m.group(1))
        types.append(check_sentence(m.group(2)))
    return types


def main(argv):
    if len(argv) == 2 and argv[1] == "--self-test":
        good = "$IIALR,120000.00,001,A,V,CARGO LIQUEFACTION HOLD 1*22"
        check_sentence(good)
        try:
            check_sentence(good[:-1] + "3")
        except pynmea2.ChecksumError:
            print("OK self-test")
            return 0
        print("FAIL: corrupted checksum accepted")
        return 1
    count = {}
    with open(argv[1]) as f:
        for n, hexline in enumerate(f, 1):
            try:
                for t in check_datagram(bytes.fromhex(hexline.strip())):
                    count[t] = count.get(t, 0) + 1
            except Exception as e:  # report which datagram failed, and why
                print("FAIL datagram %d: %s: %s" % (n, type(e).__name__, e))
                return 1
    print("OK %d %s" % (sum(count.values()), " ".join("%s=%d" % kv for kv in sorted(count.items()))))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
