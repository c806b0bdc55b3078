"""What the viz/ scripts share on their command line: one-line errors with exit code 2, and the
joining of rendered frames into an MP4."""
import argparse
import subprocess
import sys


def fail(program, message):
    """One line on stderr naming the script, and exit code 2 (bad arguments or input)."""
    print(f"{program}: {message}", file=sys.stderr)
    sys.exit(2)


def parser(program, description):
    """An argument parser whose errors are one line on stderr and exit code 2."""
    class Parser(argparse.ArgumentParser):
        def error(self, message):
            fail(program, f"{message} (see --help)")

    return Parser(prog=program, description=description, formatter_class=argparse.RawDescriptionHelpFormatter)


def join_frames(ffmpeg, frame_pattern, movie, fps):
    """Joins PNG frames (a printf pattern such as frame_%05d.png) into an H.264 MP4 at `fps`."""
    subprocess.run([ffmpeg, "-y", "-loglevel", "error", "-framerate", f"{fps:g}", "-i", frame_pattern,
                    "-pix_fmt", "yuv420p", "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", movie], check=True)
    print(movie)
