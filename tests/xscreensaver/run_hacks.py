#!/usr/bin/env python3
"""Debian's xscreensaver GL hacks on softgl and on Mesa, side by side.

    run_hacks.py --libdir LIB [--hacks FILE | --all] [--expected FILE]
                 [--seconds S] [--out DIR]

Each hack runs with -root on a private Xvfb, twice, at the same time on two
servers:

  * softgl: LD_LIBRARY_PATH=LIB and an Xvfb WITHOUT the GLX extension, so
    the hack's EGL (xscreensaver 6 makes its contexts with EGL on X11) can
    only be softgl's libEGL.so.1; its /proc/PID/maps must show libsoftgl and
    no Mesa library (libEGL_mesa, libGLX_mesa, libgallium, *_dri.so);
  * Mesa: the system's libraries (glvnd, Mesa llvmpipe), Xvfb with GLX.

A hack "renders" when it is still running after S seconds and the root
window, grabbed at S/2 and at S seconds, has at least MIN_DRAWN pixels that
are not black in one of the grabs. Hacks are random (their own seeds), so
frames are not compared pixel by pixel; the grabs are kept in --out as PNG
(when Pillow is there) to look at.

The verdict per hack is "renders", "blank" (alive, nothing drawn), "exited"
(gone before S seconds), or "mesa-mapped" (softgl run only: a Mesa library
was loaded). The check: every hack that renders on Mesa renders on softgl;
with --expected, each softgl verdict is also compared with the checked-in
list ("verdict<TAB>hack" per line), which changes only with the change that
explains it. Exit status 0 when all hold, 1 otherwise, 77 when xscreensaver's
GL hacks or Xvfb are not installed (a stated prerequisite).
"""
import argparse
import array
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time

HACK_DIR = '/usr/libexec/xscreensaver'
MIN_DRAWN = 100
SCREEN = '640x480x24'
MESA_LIBS = ('libEGL_mesa', 'libGLX_mesa', 'libgallium', '_dri.so', 'libOSMesa')


def gl_hacks():
    """The hacks of the xscreensaver-gl and -gl-extra packages."""
    names = set()
    for pkg in ('xscreensaver-gl', 'xscreensaver-gl-extra'):
        try:
            out = subprocess.run(['dpkg', '-L', pkg], capture_output=True, text=True).stdout
        except OSError:
            continue
        for line in out.splitlines():
            if line.startswith(HACK_DIR + '/') and os.access(line, os.X_OK) and os.path.isfile(line):
                names.add(os.path.basename(line))
    # Not hacks: the package's helper that prints the GL visual, and the
    # Perl/shell helpers some hacks call.
    names.discard('xscreensaver-gl-visual')
    return sorted(n for n in names if not n.endswith(('.pl', '.sh')))


class Xvfb:
    def __init__(self, glx):
        self.glx = glx
        self.proc = None
        self.display = None

    def __enter__(self):
        for num in range(140, 240):
            if os.path.exists('/tmp/.X%d-lock' % num):
                continue
            args = ['Xvfb', ':%d' % num, '-noreset', '-nolisten', 'tcp', '-screen', '0', SCREEN]
            if not self.glx:
                args += ['-extension', 'GLX']
            self.proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            self.display = ':%d' % num
            for _ in range(100):
                if os.path.exists('/tmp/.X11-unix/X%d' % num):
                    return self
                if self.proc.poll() is not None:
                    break
                time.sleep(0.05)
            if self.proc.poll() is None:
                return self
        raise RuntimeError('could not start Xvfb')

    def __exit__(self, *exc):
        if self.proc and self.proc.poll() is None:
            self.proc.terminate()
            self.proc.wait()


def grab_root(display):
    """The root window as (width, height, stride, pixels) from xwd, the
    pixels as 32-bit words 0x..RRGGBB in the machine's byte order."""
    data = subprocess.run(['xwd', '-root', '-silent', '-display', display], capture_output=True).stdout
    if len(data) < 100:
        return None
    fields = struct.unpack('>25I', data[:100])
    header_size, width, height, byte_order = fields[0], fields[4], fields[5], fields[7]
    bits_per_pixel, bytes_per_line, ncolors = fields[11], fields[12], fields[19]
    if bits_per_pixel != 32:
        return None
    start = header_size + 12 * ncolors
    words = array.array('I', data[start:start + bytes_per_line * height])
    if (byte_order == 0) != (sys.byteorder == 'little'):  # 0: LSBFirst
        words.byteswap()
    return width, height, bytes_per_line // 4, words


def drawn_pixels(shot):
    """Pixels that are not black (the padding byte ignored)."""
    width, height, stride, words = shot
    return sum(1 for y in range(height) for p in words[y * stride:y * stride + width] if p & 0xFFFFFF)


def save_png(shot, path):
    try:
        from PIL import Image
    except ImportError:
        return
    width, height, stride, words = shot
    little = array.array('I', words)
    if sys.byteorder != 'little':
        little.byteswap()
    im = Image.frombuffer('RGBX', (width, height), little.tobytes(), 'raw', 'BGRX', 4 * stride, 1)
    im.convert('RGB').save(path)


def start_hack(hack, display, libdir):
    env = dict(os.environ, DISPLAY=display)
    env.pop('LD_LIBRARY_PATH', None)
    if libdir:
        env['LD_LIBRARY_PATH'] = libdir
    return subprocess.Popen([os.path.join(HACK_DIR, hack), '-root'], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, start_new_session=True)


def mapped_mesa(pid):
    try:
        with open('/proc/%d/maps' % pid) as f:
            maps = f.read()
    except OSError:
        return None, None
    return 'libsoftgl' in maps, any(m in maps for m in MESA_LIBS)


def stop(proc):
    if proc.poll() is None:
        try:
            os.killpg(proc.pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
        try:
            proc.wait(timeout=3)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    err = proc.stderr.read().decode(errors='replace').strip().splitlines() if proc.stderr else []
    return err[-1] if err else ''


def run_pair(hack, softgl_x, mesa_x, libdir, seconds, out):
    runs = {'softgl': (softgl_x, libdir), 'mesa': (mesa_x, None)}
    procs = {impl: start_hack(hack, x.display, lib) for impl, (x, lib) in runs.items()}
    best = {impl: 0 for impl in runs}
    maps = {}
    for step in range(2):
        time.sleep(seconds / 2)
        for impl, (x, _) in runs.items():
            if procs[impl].poll() is not None:
                continue
            if impl == 'softgl' and impl not in maps:
                maps[impl] = mapped_mesa(procs[impl].pid)
            shot = grab_root(x.display)
            if shot:
                best[impl] = max(best[impl], drawn_pixels(shot))
                if out and step == 1:
                    save_png(shot, os.path.join(out, '%s.%s.png' % (hack, impl)))
    verdicts = {}
    for impl in runs:
        alive = procs[impl].poll() is None
        last = stop(procs[impl])
        if not alive:
            verdicts[impl] = ('exited', last)
        elif impl == 'softgl' and maps.get(impl, (None, None))[1]:
            verdicts[impl] = ('mesa-mapped', '')
        elif impl == 'softgl' and not maps.get(impl, (None, None))[0]:
            verdicts[impl] = ('exited', 'libsoftgl not mapped')
        elif best[impl] >= MIN_DRAWN:
            verdicts[impl] = ('renders', '%d pixels' % best[impl])
        else:
            verdicts[impl] = ('blank', '%d pixels' % best[impl])
    return verdicts


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--libdir', required=True)
    ap.add_argument('--hacks', help='file with one hack name per line (# comments); default: --all')
    ap.add_argument('--all', action='store_true', help="every hack of xscreensaver-gl and -gl-extra")
    ap.add_argument('--expected', help='checked-in softgl verdicts to compare with')
    ap.add_argument('--seconds', type=float, default=6.0)
    ap.add_argument('--out', help='directory for the grabs (PNG) and results.txt')
    args = ap.parse_args()

    if not shutil.which('Xvfb') or not shutil.which('xwd') or not os.path.isdir(HACK_DIR):
        print('SKIP: needs Xvfb, xwd and xscreensaver-gl (tests/xscreensaver/DEPENDENCIES)')
        return 77
    installed = gl_hacks()
    if args.hacks:
        with open(args.hacks) as f:
            hacks = [l.split('#')[0].strip() for l in f if l.split('#')[0].strip()]
        missing = [h for h in hacks if h not in installed]
        if missing:
            print('SKIP: hacks not installed: %s' % ' '.join(missing))
            return 77
    else:
        hacks = installed
    if not hacks:
        print('SKIP: no xscreensaver GL hack installed')
        return 77
    expected = {}
    if args.expected:
        with open(args.expected) as f:
            for line in f:
                if line.strip() and not line.startswith('#'):
                    verdict, name = line.rstrip('\n').split('\t')
                    expected[name] = verdict
    out = args.out or tempfile.mkdtemp(prefix='xss-')
    os.makedirs(out, exist_ok=True)

    problems = []
    counts = {}
    lines = []
    with Xvfb(glx=False) as softgl_x, Xvfb(glx=True) as mesa_x:
        for hack in hacks:
            v = run_pair(hack, softgl_x, mesa_x, os.path.abspath(args.libdir), args.seconds, out)
            s, m = v['softgl'][0], v['mesa'][0]
            counts[(s, m)] = counts.get((s, m), 0) + 1
            line = '%-22s softgl %-11s %-24s mesa %-8s %s' % (hack, s, v['softgl'][1][:24], m, v['mesa'][1][:40])
            print(line, flush=True)
            lines.append('%s\t%s\t%s' % (s, m, hack))
            if m == 'renders' and s != 'renders':
                problems.append('%s renders on Mesa but is %s on softgl (%s)' % (hack, s, v['softgl'][1]))
            if hack in expected and expected[hack] != s:
                problems.append('%s: expected %s on softgl, got %s' % (hack, expected[hack], s))
    with open(os.path.join(out, 'results.txt'), 'w') as f:
        f.write('# softgl\tmesa\thack\n' + '\n'.join(lines) + '\n')
    both = sum(n for (s, m), n in counts.items() if s == m == 'renders')
    on_mesa = sum(n for (s, m), n in counts.items() if m == 'renders')
    print('%d hacks: %d render on Mesa, %d of them on softgl; %d render on softgl only' % (
        len(hacks), on_mesa, both, sum(n for (s, m), n in counts.items() if s == 'renders' and m != 'renders')))
    print('grabs and results in %s' % out)
    for p in problems:
        print('FAIL: ' + p)
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
