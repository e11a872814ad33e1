# The environment the parallel tests run Open MPI in, sourced by each: CI runs as root, which Open
# MPI refuses unless told; more ranks than cores; and containers often forbid the cross-memory
# attach of Open MPI's shared-memory transport.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none
