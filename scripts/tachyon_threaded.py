"""The environment that makes tachyon-nox use Tachyon's threaded library.

Debian's default libtachyon is the MPI flavour, one thread per rank, which ignores -numthreads
(../shared/CLUSTER-NOTES.md); a folder holding a libtachyon.so.0 link to the threaded build,
put first on LD_LIBRARY_PATH, swaps it in. Shared by tachyon_compare.py and
bench/vs_tachyon.py.
"""
import os

THREADED_TACHYON = "/usr/lib/x86_64-linux-gnu/libtachyon-mt-thr.so.0"


def threaded_tachyon_env(out_dir):
    """os.environ with tachyon-nox pointed at the threaded library (a link under out_dir), or
    None where that library is not installed."""
    if not os.path.exists(THREADED_TACHYON):
        return None
    libdir = os.path.join(out_dir, "tachyon-threaded-lib")
    os.makedirs(libdir, exist_ok=True)
    link = os.path.join(libdir, "libtachyon.so.0")
    if not os.path.islink(link):
        os.symlink(THREADED_TACHYON, link)
    return dict(os.environ, LD_LIBRARY_PATH=libdir)
