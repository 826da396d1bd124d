"""Runs the shared checker's own main() on many (device, design) pairs in one Python process.

The C++ tests ask ../shared/tools/verify_design.py for a verdict about 150 times; a new
interpreter spends ~0.7 s importing numpy and scipy before it checks anything. This keeps one
interpreter: each stdin line "DEVICE<TAB>DESIGN" gets one stdout line, the exit code the command
`verify_design.py DEVICE DESIGN` would have given (an uncaught exception: 1, as Python's own).

    python3 verify_server.py PATH/TO/verify_design.py
"""
import contextlib
import importlib.util
import io
import sys
import traceback

spec = importlib.util.spec_from_file_location("verify_design", sys.argv[1])
checker = importlib.util.module_from_spec(spec)
spec.loader.exec_module(checker)

for line in sys.stdin:
    device, design = line.rstrip("\n").split("\t")
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
        try:
            rc = checker.main([device, design])
        except SystemExit as e:  # argparse
            rc = e.code if isinstance(e.code, int) else 2
        except Exception:  # what a fresh interpreter would print and exit 1 for
            traceback.print_exc()
            rc = 1
    print(rc, flush=True)
