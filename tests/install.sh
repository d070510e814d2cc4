#!/bin/sh
# tests/install.sh - `make install` into a staging folder, then a program built
# against the installed header and library through pkg-config runs.
# Ends with "N passed, N failed".
stage=$(pwd)/build/test/stage
rm -rf "$stage"
pass=0
fail=0
if make -s install DESTDIR="$stage" PREFIX=/usr/local > build/test/install.log 2>&1 &&
   [ -x "$stage/usr/local/bin/luz" ] && [ -f "$stage/usr/local/include/luz.h" ] &&
   [ -f "$stage/usr/local/lib/libluz.a" ] && [ -f "$stage/usr/local/lib/libluz.so" ] &&
   [ -f "$stage/usr/local/lib/pkgconfig/luz.pc" ]; then
    pass=$((pass + 1)); echo "PASS install_files"
else
    fail=$((fail + 1)); echo "FAIL install_files"; sed 's/^/    /' build/test/install.log | tail -5
fi
pc="$stage/usr/local/lib/pkgconfig"
cflags=$(PKG_CONFIG_PATH="$pc" PKG_CONFIG_SYSROOT_DIR="$stage" pkg-config --cflags luz 2>/dev/null)
libs=$(PKG_CONFIG_PATH="$pc" PKG_CONFIG_SYSROOT_DIR="$stage" pkg-config --libs luz 2>/dev/null)
slibs=$(PKG_CONFIG_PATH="$pc" PKG_CONFIG_SYSROOT_DIR="$stage" pkg-config --static --libs-only-other --libs-only-l luz 2>/dev/null | sed 's/-lluz//')
if ${CC:-cc} $cflags tests/api/embed.c -o build/test/embed-installed $libs \
       > build/test/install-cc.log 2>&1 &&
   LD_LIBRARY_PATH="$stage/usr/local/lib" ./build/test/embed-installed >> build/test/install-cc.log 2>&1; then
    pass=$((pass + 1)); echo "PASS install_pkg_config_program"
else
    fail=$((fail + 1)); echo "FAIL install_pkg_config_program"; sed 's/^/    /' build/test/install-cc.log | tail -5
fi
if ${CC:-cc} $cflags tests/api/embed.c -o build/test/embed-static "$stage/usr/local/lib/libluz.a" \
       $slibs > build/test/install-static.log 2>&1 &&
   ./build/test/embed-static >> build/test/install-static.log 2>&1; then
    pass=$((pass + 1)); echo "PASS install_static_program"
else
    fail=$((fail + 1)); echo "FAIL install_static_program"; sed 's/^/    /' build/test/install-static.log | tail -5
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
