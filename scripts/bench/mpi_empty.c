/* The floor under fastrt-mpi's start-up: an MPI program that does nothing but MPI_Init and
 * MPI_Finalize, timed by scripts/bench/mpi.sh beside fastrt-mpi's 1x1 render. */
#include <mpi.h>

int main(int argc, char** argv) {
    MPI_Init(&argc, &argv);
    MPI_Finalize();
    return 0;
}
