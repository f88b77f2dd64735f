# The distributed engine: blocks handed to MPI ranks (Open MPI from Debian).
aerial_lift_library(aerial_lift_distributed
  SOURCES block_queue.cc mpi_block_queue.cc
  DEPENDS aerial_lift_core MPI::MPI_C Threads::Threads)
# The C API only (Open MPI's and MPICH's mpi.h would otherwise pull their deprecated C++ bindings).
target_compile_definitions(aerial_lift_distributed PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
