#!/bin/sh
# tests/preview/run.sh - runs the window test (tests/preview/window_test.c)
# in a real window: under Xvfb when xvfb-run exists, else on $DISPLAY, else
# skips.  Ends with "N passed, N failed" (0 and 0 when skipped).
#   sh tests/preview/run.sh [build/test/preview_window]
bin=${1:-build/test/preview_window}
if [ ! -x "$bin" ]; then
    echo "FAIL preview window test: $bin is not built (make $bin)"
    echo "0 passed, 1 failed"
    exit 1
fi
if command -v xvfb-run > /dev/null 2>&1; then
    exec xvfb-run -a -s "-screen 0 800x600x24" "$bin"
elif [ -n "$DISPLAY" ]; then
    exec "$bin"
else
    echo "skipped: no xvfb-run and no DISPLAY (Debian package xvfb)"
    echo "0 passed, 0 failed"
fi
