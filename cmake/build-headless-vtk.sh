#!/usr/bin/env bash
# Builds the VTK 9.1 of a headless configuration (vtk9.1-osmesa, vtk9.1-egl): Debian's own VTK
# source package, configured for OSMesa or EGL with no X at all and only the modules the project
# uses, into a machine-wide cache keyed by the source version, the platform and the flags, so
# that a second clone or CI on the same machine reuses it. Prints the install prefix (VTK_DIR is
# PREFIX/lib/cmake/vtk-9.1).
#
#   cmake/build-headless-vtk.sh osmesa|egl [--print-prefix]   (--print-prefix: only say where)
#
# Environment: PSS_CACHE_DIR (default /var/cache/pss as root, else ~/.cache/pss), PSS_JOBS.
#
# Why each step (measured and verified on these machines):
# - Debian's VTK is built for X11 only; its source package builds for OSMesa
#   (VTK_OPENGL_HAS_OSMESA) or EGL (VTK_OPENGL_HAS_EGL) with VTK_USE_X off and offscreen
#   windows by default.
# - The dfsg tarball leaves some ThirdParty sources out, so the system libraries Debian uses are
#   taken instead (VTK_MODULE_USE_EXTERNAL_VTK_*), exprtk internal.
# - Debian's libGLEW is built for GLX: linked against it the OSMesa window fails ("GLEW could not
#   be initialized: Missing GL version"), and an EGL one has no GLX to ask. Debian's glew source
#   builds for either as a static library in seconds (make SYSTEM=linux-osmesa | linux-egl).
set -euo pipefail

PLATFORM=${1:-}
case "$PLATFORM" in
  osmesa) PLATFORM_FLAG=VTK_OPENGL_HAS_OSMESA PACKAGES="libosmesa6-dev" ;;
  # glvnd's libEGL and libOpenGL; Mesa's EGL vendor library drives llvmpipe without a display.
  egl) PLATFORM_FLAG=VTK_OPENGL_HAS_EGL PACKAGES="libegl-dev libopengl-dev libegl-mesa0" ;;
  *) printf '[pss headless] error: the platform must be osmesa or egl, not "%s"\n' "$PLATFORM" >&2; exit 2 ;;
esac
shift

log() { printf '[pss %s] %s\n' "$PLATFORM" "$*" >&2; }
die() { printf '[pss %s] error: %s\n' "$PLATFORM" "$*" >&2; exit 1; }

JOBS=${PSS_JOBS:-$(nproc)}
if [ -n "${PSS_CACHE_DIR:-}" ]; then
  CACHE=$PSS_CACHE_DIR
elif [ "$(id -u)" = 0 ]; then
  CACHE=/var/cache/pss
else
  CACHE=${XDG_CACHE_HOME:-$HOME/.cache}/pss
fi

# The modules: the project's (CMakeLists.txt, pss_vtk_components) and the issue's set.
MODULES="CommonCore CommonDataModel CommonExecutionModel CommonMath CommonComputationalGeometry
  FiltersCore FiltersGeneral FiltersGeometry FiltersModeling FiltersSources
  IOGeometry IOImage IOLegacy IOPLY IOXML ImagingCore InteractionStyle ParallelCore
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingUI RenderingVolume
  RenderingVolumeOpenGL2 TestingRendering"
EXTERNAL="doubleconversion eigen expat freetype glew jpeg jsoncpp lz4 lzma png tiff utf8 zlib"

vtk_flags() {
  local g m e
  echo "-DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON -DVTK_BUILD_TESTING=OFF"
  echo "-DVTK_WRAP_PYTHON=OFF -DVTK_WRAP_JAVA=OFF -DVTK_ENABLE_REMOTE_MODULES=OFF"
  echo "-D$PLATFORM_FLAG=ON -DVTK_USE_X=OFF -DVTK_DEFAULT_RENDER_WINDOW_OFFSCREEN=ON"
  for g in Imaging MPI Qt Rendering StandAlone Views Web; do echo "-DVTK_GROUP_ENABLE_$g=DONT_WANT"; done
  for m in $MODULES; do echo "-DVTK_MODULE_ENABLE_VTK_$m=YES"; done
  for e in $EXTERNAL; do echo "-DVTK_MODULE_USE_EXTERNAL_VTK_$e=ON"; done
  echo "-DVTK_MODULE_USE_EXTERNAL_VTK_exprtk=OFF"
}

# The key: Debian's VTK version (the binary package's, which is the source's), the platform and
# the flags. The OSMesa recipe's text is the one its cached builds were keyed by.
VERSION=$(dpkg-query -W -f='${Version}' libvtk9.1 2>/dev/null || true)
[ -n "$VERSION" ] || die "libvtk9.1 is not installed (./pss deps installs it)"
RECIPE="recipe 1; $(vtk_flags | tr '\n' ' ')"
HASH=$(printf '%s' "$RECIPE" | sha1sum | cut -c1-10)
KEY="vtk-$(printf '%s' "$VERSION" | tr -c 'A-Za-z0-9.\n' '_')-$PLATFORM-$HASH"
PREFIX=$CACHE/$KEY/prefix
if [ "${1:-}" = --print-prefix ]; then
  echo "$PREFIX"
  exit 0
fi
if [ -f "$CACHE/$KEY/.complete" ]; then
  log "cached: $PREFIX"
  echo "$PREFIX"
  exit 0
fi

# One build of a key at a time on the machine: a second clone (or CI beside a developer) waits
# for the first and reuses what it built, instead of rebuilding the same folder under it. The
# lock is the kernel's (flock), so a build that dies releases it; .complete is written last, so
# a build that failed half-way is never taken for a built one.
mkdir -p "$CACHE"
exec 9>"$CACHE/$KEY.lock"
if ! flock -n 9; then
  log "another build of $KEY is running on this machine: waiting for it"
  flock 9
fi
if [ -f "$CACHE/$KEY/.complete" ]; then
  log "built by the run we waited for: $PREFIX"
  echo "$PREFIX"
  exit 0
fi

# Packages: the platform's headers and libraries, and dpkg-dev for apt-get source.
missing=""
for p in $PACKAGES dpkg-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing="$missing $p"
done
if [ -n "$missing" ]; then
  [ "$(id -u)" = 0 ] || die "missing Debian packages; as root run: apt-get install -y$missing"
  log "installing:$missing"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
    -o DPkg::Lock::Timeout=1800 $missing >&2
fi

# Debian's source list, mirrored as deb-src (deb822 .sources or one-line .list entries).
srclist=/etc/apt/sources.list.d/pss-deb-src.sources
if ! apt-cache showsrc vtk9 2>/dev/null | grep -q '^Package: vtk9'; then
  [ "$(id -u)" = 0 ] || die "no deb-src entries for Debian's sources; as root, add them (this script does: $srclist)"
  log "adding deb-src entries mirroring the system's Debian sources ($srclist)"
  {
    for f in /etc/apt/sources.list.d/*.sources; do
      [ -f "$f" ] && [ "$f" != "$srclist" ] && grep -q 'debian' "$f" && sed 's/^Types: deb$/Types: deb-src/' "$f" && echo
    done
    if [ -f /etc/apt/sources.list ]; then
      grep -E '^deb ' /etc/apt/sources.list | sed 's/^deb /deb-src /' |
        awk '{print "Types: deb-src\nURIs: " $2 "\nSuites: " $3 "\nComponents: " $4 "\n"}'
    fi
  } > "$srclist"
  apt-get update -q >&2
fi

mkdir -p "$CACHE/$KEY"
SRC=$CACHE/$KEY/src
rm -rf "$CACHE/$KEY/build" "$PREFIX"
if [ ! -f "$SRC/.fetched" ]; then
  rm -rf "$SRC"
  mkdir -p "$SRC"
  chmod 777 "$SRC" # apt's sandbox user downloads into it
  log "fetching Debian's sources: vtk9 $VERSION and glew"
  (cd "$SRC" && apt-get source -q "vtk9=$VERSION" glew >&2) || die "apt-get source vtk9 glew failed"
  touch "$SRC/.fetched"
fi
VTK_SRC=$(ls -d "$SRC"/vtk9-*/ | head -n 1)
GLEW_SRC=$(ls -d "$SRC"/glew-*/ | head -n 1)
[ -d "$VTK_SRC" ] && [ -d "$GLEW_SRC" ] || die "unpacked sources not found in $SRC"

log "building glew for $PLATFORM (static)"
make -C "$GLEW_SRC" -j "$JOBS" SYSTEM=linux-$PLATFORM glew.lib.static >&2
GLEW_LIB=$(ls "$GLEW_SRC"/lib/libGLEW.a)

log "configuring VTK $VERSION for $PLATFORM (no X)"
# shellcheck disable=SC2046
cmake -S "$VTK_SRC" -B "$CACHE/$KEY/build" -G Ninja -DCMAKE_INSTALL_PREFIX="$PREFIX" \
  -DGLEW_INCLUDE_DIR="$GLEW_SRC/include" -DGLEW_LIBRARY="$GLEW_LIB" \
  $(vtk_flags) > "$CACHE/$KEY/configure.log" 2>&1 ||
  { tail -n 40 "$CACHE/$KEY/configure.log" >&2; die "VTK's configuration failed ($CACHE/$KEY/configure.log)"; }

log "building VTK for $PLATFORM, $JOBS jobs (about 30 min on 2 cores; progress every 100 steps)"
started=$(date +%s)
set +e
cmake --build "$CACHE/$KEY/build" -j "$JOBS" 2>&1 | tee "$CACHE/$KEY/build.log" |
  awk -v t0="$started" -v p="$PLATFORM" '/^\[[0-9]+\/[0-9]+\]/ { split(substr($1, 2), a, "/"); n = a[1] + 0;
    if (n % 100 == 0 || n == a[2] + 0) { cmd = "date +%s"; cmd | getline now; close(cmd);
      printf "[pss %s] VTK %d/%d steps, %d s\n", p, n, a[2], now - t0 > "/dev/stderr" } }'
rc=${PIPESTATUS[0]}
set -e
if [ "$rc" != 0 ]; then
  grep -E 'error|FAILED' "$CACHE/$KEY/build.log" | head -n 20 >&2
  die "VTK's build failed ($CACHE/$KEY/build.log)"
fi
cmake --install "$CACHE/$KEY/build" > "$CACHE/$KEY/install.log" 2>&1 || die "VTK's install failed"
log "built in $(( $(date +%s) - started )) s: $PREFIX"
# The build tree is not needed any more (the prefix is): keep the cache small.
rm -rf "$CACHE/$KEY/build" "$SRC"
touch "$CACHE/$KEY/.complete"
echo "$PREFIX"
