#!/usr/bin/env python3
"""Replays `mountwise design ... --threads 2 --timings-trace FILE`: for every batch of chain blocks,
the makespan two undisturbed, equally fast threads would reach under each schedule, computed from
the tasks' measured thread-CPU times. A quiet-machine proxy for the balance of the schedules that
holds on a loaded machine (docs/benchmarks.md, issue 13, session 17).

  python3 bench/replay_schedule.py TRACE...

Columns: the tasks' CPU, the ideal max(sum / 2, longest task), the makespan of the thread that
actually ran the tasks (meaningless under load: the caller runs whatever a descheduled worker
leaves), and the replays: shared queue in the trace's order (longest last block first), homes
(own tasks from the front, then the others' from the back, as core/optim/task_runner.cpp), and
an oracle that knows every task's cost in advance (longest first)."""
import sys


def shared(costs, threads):
    t = [0.0] * threads
    for c in costs:
        i = t.index(min(t))
        t[i] += c
    return max(t)


def homed(costs, homes, threads):
    own = [[c for c, h in zip(costs, homes) if h == k] for k in range(threads)]
    front, back = [0] * threads, [len(o) for o in own]
    t, done = [0.0] * threads, [False] * threads
    while True:
        live = [i for i in range(threads) if not done[i]]
        if not live:
            return max(t)
        k = min(live, key=lambda i: t[i])
        if front[k] < back[k]:
            t[k] += own[k][front[k]]
            front[k] += 1
            continue
        v = max(range(threads), key=lambda v: back[v] - front[v])
        if back[v] <= front[v]:
            done[k] = True
            continue
        back[v] -= 1
        t[k] += own[v][back[v]]


def replay(path, threads=2):
    sums = {}
    for line in open(path):
        if line.startswith('#'):
            continue
        head, tasks = line.split('|')
        steps, parts, _ = map(int, head.split())
        fields = [x.split(':') for x in tasks.split()]
        cpu = [float(f[0]) * 1e-6 for f in fields]
        ran = [int(f[1]) for f in fields]
        home = [min(int(f[2]), threads - 1) for f in fields]
        per = [0.0] * max(threads, max(ran) + 1)
        for c, r in zip(cpu, ran):
            per[r] += c
        row = [1, sum(cpu), max(sum(cpu) / threads, max(cpu)), max(per), shared(cpu, threads),
               homed(cpu, home, threads), shared(sorted(cpu, reverse=True), threads)]
        for key in ('all', 'first blocks of a stage' if steps < 16 else 'full blocks',
                    'under 20 parts' if parts < 20 else '20 parts and more'):
            acc = sums.setdefault(key, [0.0] * len(row))
            for i, x in enumerate(row):
                acc[i] += x
    print(path)
    print('  %-24s %7s %8s %8s %8s %8s %8s %8s' % ('batches', 'count', 'tasks', 'ideal', 'actual', 'shared',
                                                   'homes', 'oracle'))
    for key, a in sums.items():
        over = lambda x: 100.0 * (x / a[2] - 1)
        print('  %-24s %7d %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f   over ideal: shared %+.1f%%, homes %+.1f%%, '
              'oracle %+.1f%%' % (key, a[0], a[1], a[2], a[3], a[4], a[5], a[6], over(a[4]), over(a[5]),
                                  over(a[6])))


if __name__ == '__main__':
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for p in sys.argv[1:]:
        replay(p)
