#!/usr/bin/env python3
"""Instructions per event of each JIT-compiled method, from a callgrind run of the JVM.

usage: callgrind_jit.py CALLGRIND_OUT PERF_MAP EVENTS [METHOD_ADDRESS_HEX]

CALLGRIND_OUT: written by valgrind --tool=callgrind --dump-instr=yes; PERF_MAP: the
/tmp/perf-PID.map the JVM wrote with -XX:+DumpPerfMapAtExit (names the compiled code's address
ranges); EVENTS: events processed in the run (events x passes). Prints the methods by
instructions per event. With METHOD_ADDRESS_HEX (the start of one compiled method, from the
list), also prints a histogram of how often its instructions ran per event, which separates the
path every event takes from the rarer ones. When valgrind ran with --branch-sim=yes, also prints
each method's mispredicted conditional branches per event (callgrind's simple predictor, far
worse than the CPU's: a pointer to the data-dependent branches, not a count of the real ones).
See docs/performance-history.md (ELiSeD, sixth and seventh looks) and the recipe in docs/performance.md.
"""
import bisect
import collections
import re
import sys


def main():
    out, mapf, events = sys.argv[1], sys.argv[2], int(sys.argv[3])
    maps = []
    for line in open(mapf):
        a, size, name = line.rstrip('\n').split(' ', 2)
        maps.append((int(a, 16), int(size, 16), name))
    maps.sort()
    starts = [m[0] for m in maps]
    per_ip = collections.Counter()
    mispredicted = collections.Counter()
    columns = []
    ip, after_call = 0, False
    # cost lines: "<instr> <line> <Ir>", positions absolute (0x..), relative (+n, -n) or the same (*)
    pat = re.compile(r'^(0x[0-9a-f]+|\+\d+|-\d+|\*)\s+(\S+)\s+(\d+)((?:\s+\d+)*)')
    for line in open(out):
        if line.startswith('events:'):
            columns = line.split()[1:]
            continue
        if line.startswith('calls='):
            after_call = True
            continue
        m = pat.match(line)
        if not m:
            continue
        p = m.group(1)
        if p.startswith('0x'):
            ip = int(p, 16)
        elif p[0] == '+':
            ip += int(p[1:])
        elif p[0] == '-':
            ip -= int(p[1:])
        if after_call:  # the inclusive cost of a call, already counted in the callee
            after_call = False
            continue
        per_ip[ip] += int(m.group(3))
        if 'Bcm' in columns:
            rest = m.group(4).split()
            k = columns.index('Bcm') - 1
            if k < len(rest):
                mispredicted[ip] += int(rest[k])
    per_method = collections.Counter()
    miss_method = collections.Counter()
    for a, n in per_ip.items():
        i = bisect.bisect_right(starts, a) - 1
        if i >= 0 and maps[i][0] <= a < maps[i][0] + maps[i][1]:
            name = '%s @%x' % (re.sub(r'\(.*', '', maps[i][2]), maps[i][0])
        else:
            name = '(not compiled Java)'
        per_method[name] += n
        miss_method[name] += mispredicted[a]
    for name, n in per_method.most_common(20):
        miss = '  %5.2f mispredicted/event' % (miss_method[name] / events) if mispredicted else ''
        print('%8.1f instructions/event%s  %s' % (n / events, miss, name))
    if len(sys.argv) > 4:
        base = int(sys.argv[4], 16)
        size = next(m[1] for m in maps if m[0] == base)
        freq = collections.Counter()
        for a, n in per_ip.items():
            if base <= a < base + size and n:
                freq[round(n / events, 2)] += 1
        print('runs per event: instructions (their share of the method per event)')
        for f, k in sorted(freq.items(), key=lambda x: -x[0] * x[1])[:12]:
            print('%6.2f: %4d (%.1f)' % (f, k, f * k))


if __name__ == '__main__':
    main()
