#!/usr/bin/python3
"""The README's "Two commands", as written (read from README.md, never copied).

    /usr/bin/python3 tests/readme_test.py SOURCE_DIR BUILD_DIR

The block under the heading "Two commands" (the first fenced ```sh block
after it, read with markdown-it) must hold exactly two commands, one per
line, comments aside:
  1. the first is `bash scripts/setup.sh && REST`. scripts/test.sh has run
     setup.sh already, so REST runs as written, through bash, in a fresh
     directory that links every top-level entry of the checkout but
     `results/` (and `build/` to BUILD_DIR): it must exit 0 and write every
     figure that the paragraph after the block names (inline code ending in
     `.png`, in the directory it names ending in `figures/`), each a PNG
     image that matplotlib reads, with pixels that are not all one colour;
  2. the second must be a line of .ci/run (CI runs exactly it), and name a
     script that exists.
A README edit that breaks either command fails here. Exit status 1 on any
failure, with what failed (the fresh directory is then kept).
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

import markdown_it
import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402

SETUP = "bash scripts/setup.sh && "


def fail(message):
    print(f"FAIL {message}")
    sys.exit(1)


def two_commands(readme_path):
    """The commands of the block and the inline code of the paragraph after it."""
    with open(readme_path, encoding="utf-8") as f:
        tokens = markdown_it.MarkdownIt().parse(f.read())
    heading = None
    for i, token in enumerate(tokens):
        if (token.type == "inline" and token.content.strip() == "Two commands"
                and i > 0 and tokens[i - 1].type == "heading_open"):
            heading = i
            break
    if heading is None:
        fail(f"{readme_path}: no heading 'Two commands'")
    fence = next((i for i in range(heading, len(tokens))
                  if tokens[i].type == "fence"), None)
    if fence is None or tokens[fence].info.strip() != "sh":
        fail(f"{readme_path}: no ```sh block after the heading 'Two commands'")
    line = tokens[fence].map[0] + 1
    commands = [text.strip() for text in tokens[fence].content.splitlines()
                if text.strip() and not text.strip().startswith("#")]
    codes = []
    after = next((i for i in range(fence + 1, len(tokens))
                  if tokens[i].type == "inline"), None)
    if after is not None:
        codes = [child.content for child in tokens[after].children or []
                 if child.type == "code_inline"]
    return line, commands, codes


def fresh_directory(source, build):
    """A directory linking the checkout's top-level entries but results/."""
    work = tempfile.mkdtemp(prefix="gelnet-readme-")
    for name in os.listdir(source):
        if name in ("results", "build", ".git"):
            continue
        os.symlink(os.path.join(source, name), os.path.join(work, name))
    os.symlink(build, os.path.join(work, "build"))
    return work


def check_png(path):
    try:
        image = matplotlib.image.imread(path)
    except Exception as e:  # noqa: BLE001 (any reader error fails the check)
        fail(f"{path}: not a PNG image matplotlib reads ({e})")
    if image.ndim < 2 or image.shape[0] < 50 or image.shape[1] < 50:
        fail(f"{path}: image of shape {image.shape}, too small to be a figure")
    if np.all(image == image.flat[0]):
        fail(f"{path}: every pixel is the same colour")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    source, build = (os.path.abspath(p) for p in sys.argv[1:])
    readme = os.path.join(source, "README.md")
    line, commands, codes = two_commands(readme)
    where = f"{readme}:{line}"
    if len(commands) != 2:
        fail(f"{where}: the block holds {len(commands)} commands, not two: "
             f"{commands}")
    first, second = commands

    # 2. The test command is what CI runs.
    with open(os.path.join(source, ".ci", "run"), encoding="utf-8") as f:
        ci_lines = [text.strip() for text in f]
    if second not in ci_lines:
        fail(f"{where}: the second command '{second}' is not a line of .ci/run "
             f"(CI must run exactly it)")
    script = next((word for word in second.split() if word.endswith(".sh")),
                  None)
    if script is None or not os.path.isfile(os.path.join(source, script)):
        fail(f"{where}: the second command '{second}' names no script that "
             f"exists")
    print(f"ok   the second command is .ci/run's: {second}")

    # 1. The first command after setup.sh, in a fresh directory.
    if not first.startswith(SETUP):
        fail(f"{where}: the first command does not start with '{SETUP}': "
             f"{first}")
    rest = first[len(SETUP):]
    figures_dir = next((c for c in codes if c.rstrip("/").endswith("figures")),
                       None)
    figures = [c for c in codes if c.endswith(".png")]
    if figures_dir is None or not figures:
        fail(f"{where}: the paragraph after the block names no figures "
             f"directory (`.../figures/`) and figure files (`NAME.png`): "
             f"{codes}")
    work = fresh_directory(source, build)
    start = time.monotonic()
    result = subprocess.run(["bash", "-c", rest], cwd=work,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, check=False)
    seconds = time.monotonic() - start
    if result.returncode != 0:
        print(result.stdout[-4000:])
        fail(f"{where}: the first command after setup.sh exited with "
             f"{result.returncode} in {work}: {rest}")
    print(f"ok   the first command after setup.sh exits 0 in {seconds:.0f} s: "
          f"{rest}")
    for name in figures:
        path = os.path.join(work, figures_dir, name)
        if not os.path.isfile(path):
            listing = sorted(os.listdir(os.path.join(work, figures_dir))) \
                if os.path.isdir(os.path.join(work, figures_dir)) else []
            fail(f"{where}: the README promises {figures_dir}{name}, which "
                 f"the command did not write (there: {listing})")
        check_png(path)
    print(f"ok   it writes the figures the README names: "
          f"{', '.join(figures)} in {figures_dir}")
    shutil.rmtree(work)
    print("readme_test.py: all passed")


if __name__ == "__main__":
    main()
