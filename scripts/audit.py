#!/usr/bin/env python3
"""The NaN and determinism audits of every shipped scenario (scenarios/*.yaml).

  scripts/audit.py [--grove build/app/grove] [--out DIR] [--only NAME ...] [--no-sweeps]

For each scenario:
  determinism  the scenario (its sweep: left out) is run three times: with one thread for the LiDAR,
               the renderer and the guided matcher, with two, and with two again; the three
               metrics.json must be byte-identical (a run without algorithms: every file of its Recording).
  finite       no metrics.json of those runs, and no metrics.json or summary.csv of the scenario's
               full sweep (grove sweep -j 2), holds NaN or Inf: a degenerate case is a counted
               failure or a status, never a non-finite number.
Prints one line per scenario and a summary; exit status 1 when any check fails, 2 on bad usage.
A scenario whose real log is not next to the checkout is skipped, and said so.
"""
import argparse
import hashlib
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

import yaml

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# A bare NaN/Inf token as JSON or CSV writers spell it (JSON has none; a writer that lets one
# through prints nan, inf, NaN, Infinity ...).
NON_FINITE = re.compile(r'(?<![A-Za-z_])[-+]?(nan|inf|infinity)(?![A-Za-z_])', re.IGNORECASE)


def non_finite_files(folder):
    """Files named metrics.json or summary.csv under folder that hold a non-finite number."""
    bad = []
    for root, _, files in os.walk(folder):
        for name in files:
            if name in ('metrics.json', 'summary.csv'):
                path = os.path.join(root, name)
                with open(path, encoding='utf-8') as f:
                    text = f.read()
                # Strings (quoted) may say "nan" legitimately, e.g. a method named so; numbers may not.
                unquoted = re.sub(r'"(?:[^"\\]|\\.)*"', '""', text)
                if NON_FINITE.search(unquoted):
                    bad.append(os.path.relpath(path, folder))
    return bad


def run_digest(run_dir):
    """What must repeat of a run: its metrics.json, or for a run without algorithms (a Recording
    only) every file but scenario.yaml (which names the thread counts)."""
    metrics = os.path.join(run_dir, 'metrics.json')
    if os.path.exists(metrics):
        with open(metrics, 'rb') as f:
            return 'metrics.json', f.read()
    digest = hashlib.sha256()
    for root, dirs, files in os.walk(run_dir):
        dirs.sort()
        for name in sorted(files):
            path = os.path.join(root, name)
            rel = os.path.relpath(path, run_dir)
            if rel == 'scenario.yaml':
                continue
            digest.update(rel.encode() + b'\0')
            with open(path, 'rb') as f:
                digest.update(f.read())
    return 'the recording (every file)', digest.hexdigest()


def variant(scenario_file, threads, folder):
    """The scenario with its sweep: left out and its thread counts set, as a file in `folder`;
    the paths of a real log made absolute so that they still resolve from there."""
    with open(scenario_file, encoding='utf-8') as f:
        doc = yaml.safe_load(f) or {}
    doc.pop('sweep', None)
    doc.setdefault('name', os.path.splitext(os.path.basename(scenario_file))[0])
    sensors = doc.setdefault('sensors', {})
    sensors.setdefault('ladar', {})['threads'] = threads
    sensors.setdefault('camera', {})['render_threads'] = threads
    pipeline = doc.setdefault('pipeline', {})
    pipeline.setdefault('reconstruct', {}).setdefault('guided', {})['threads'] = threads
    recording = doc.get('recording', {})
    for key in ('pcap', 'gnss', 'csv'):
        if key in recording and not os.path.isabs(recording[key]):
            recording[key] = os.path.normpath(os.path.join(os.path.dirname(scenario_file), recording[key]))
    path = os.path.join(folder, 'threads%d.yaml' % threads)
    with open(path, 'w', encoding='utf-8') as f:
        yaml.safe_dump(doc, f, sort_keys=False)
    return path, [recording[k] for k in ('pcap', 'gnss', 'csv') if k in recording]


def run(command, log):
    with open(log, 'a', encoding='utf-8') as out:
        out.write('$ ' + ' '.join(command) + '\n')
        out.flush()
        return subprocess.run(command, stdout=out, stderr=out, cwd=REPO).returncode


def audit(grove, scenario_file, out, sweeps):
    name = os.path.splitext(os.path.basename(scenario_file))[0]
    folder = os.path.join(out, name)
    os.makedirs(folder, exist_ok=True)
    log = os.path.join(folder, 'audit.log')
    problems = []
    start = time.monotonic()
    metrics = []
    for k, threads in enumerate((1, 2, 2)):
        path, logs = variant(scenario_file, threads, folder)
        missing = [p for p in logs if not os.path.exists(p)]
        if missing:
            return name, 'skipped', 'its log is not here: ' + missing[0], 0.0
        run_dir = os.path.join(folder, 'run%d-threads%d' % (k + 1, threads))
        if run([grove, 'run', path, '--out', run_dir], log) != 0:
            problems.append('run %d (%d threads) failed; see %s' % (k + 1, threads, log))
            continue
        metrics.append(run_digest(run_dir))
    if len(metrics) == 3 and not (metrics[0] == metrics[1] == metrics[2]):
        problems.append('%s differs between 1 thread, 2 threads and 2 threads again' % metrics[0][0])
    points = ''
    with open(scenario_file, encoding='utf-8') as f:
        has_sweep = 'sweep' in (yaml.safe_load(f) or {})
    if sweeps and has_sweep:
        sweep_dir = os.path.join(folder, 'sweep')
        code = run([grove, 'sweep', scenario_file, '-j', '2', '--out', sweep_dir], log)
        summary = os.path.join(sweep_dir, 'summary.csv')
        rows = []
        if os.path.exists(summary):
            with open(summary, encoding='utf-8') as f:
                rows = f.read().splitlines()[1:]
        missing = sum(1 for r in rows if r.split(',')[1] != 'done')
        points = ', sweep of %d points (%d not done)' % (len(rows), missing)
        if code != 0 or missing:
            problems.append('grove sweep exited %d with %d points not done; see %s' % (code, missing, log))
    bad = non_finite_files(folder)
    if bad:
        problems.append('non-finite numbers in ' + ', '.join(bad))
    seconds = time.monotonic() - start
    if problems:
        return name, 'FAIL', '; '.join(problems), seconds
    return name, 'ok', '3 runs byte-identical (%s), all finite' % metrics[0][0] + points, seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--grove', default=os.path.join(REPO, 'build/app/grove'))
    parser.add_argument('--out', default=os.path.join(REPO, 'results/audit'))
    parser.add_argument('--only', nargs='*', help='scenario names (file stems) to audit')
    parser.add_argument('--no-sweeps', action='store_true', help='leave out the full sweeps')
    args = parser.parse_args()
    if not os.access(args.grove, os.X_OK):
        print('audit: %s is not an executable grove (build it first, or pass --grove)' % args.grove, file=sys.stderr)
        return 2
    files = sorted(os.path.join(REPO, 'scenarios', f) for f in os.listdir(os.path.join(REPO, 'scenarios'))
                   if f.endswith('.yaml'))
    if args.only:
        unknown = set(args.only) - {os.path.splitext(os.path.basename(f))[0] for f in files}
        if unknown:
            print('audit: no scenario named %s in scenarios/' % ', '.join(sorted(unknown)), file=sys.stderr)
            return 2
        files = [f for f in files if os.path.splitext(os.path.basename(f))[0] in args.only]
    if os.path.exists(args.out):
        shutil.rmtree(args.out)
    os.makedirs(args.out)
    failures = 0
    for f in files:
        name, status, what, seconds = audit(os.path.abspath(args.grove), f, args.out, not args.no_sweeps)
        failures += status == 'FAIL'
        print('%-24s %-7s %6.1f s  %s' % (name, status, seconds, what), flush=True)
    print('audit: %d scenarios, %d failed' % (len(files), failures))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
