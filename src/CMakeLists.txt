# The libraries, bottom layer first; each folder lists its own sources. docs/architecture.md
# draws the layers and the rule that holds them apart: nothing under common/ knows threads or
# MPI, and master and worker meet only through the protocol (mpi/protocol.h).
add_subdirectory(common)
add_subdirectory(master)
add_subdirectory(worker)
add_subdirectory(mpi)
add_subdirectory(app)
