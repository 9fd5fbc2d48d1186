# Tests on a private one-node Slurm cluster on loopback (local_cluster.sh), the ground the
# `versor farm` test (farm_cluster.sh) stands on. Label `slurm`; RUN_SERIAL, since each test runs three
# daemons and jobs of its own on a small machine. They are skipped (exit 77) only when Slurm or
# munge is not installed: apt-get install slurmctld slurmd slurm-client munge (and iproute2,
# for ss, which minimal images lack).
find_program(VERSOR_SLURM_BASH bash)
if(NOT VERSOR_SLURM_BASH)
    message(WARNING "bash not found: the Slurm tests are skipped")
    return()
endif()

# Preloaded by the daemons so that they bind to 127.0.0.1 wherever the machine's name resolves
# (see loopback_hostname.cpp and the top of local_cluster.sh).
add_library(versor_slurm_loopback_hostname MODULE loopback_hostname.cpp)

# versor_slurm_test(<name> <script> <timeout>): runs tests/slurm/<script>.sh. Each script stops
# itself (and its cluster) well before <timeout>, since ctest's kill at the timeout would leave
# the daemons running.
function(versor_slurm_test name script timeout)
    add_test(NAME slurm.${name} COMMAND ${VERSOR_SLURM_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh ${ARGN})
    set_tests_properties(slurm.${name} PROPERTIES
        LABELS slurm TIMEOUT ${timeout} RUN_SERIAL TRUE SKIP_RETURN_CODE 77
        ENVIRONMENT "VERSOR_SLURM_LOOPBACK_SHIM=$<TARGET_FILE:versor_slurm_loopback_hostname>")
endfunction()

versor_slurm_test(cluster_smoke cluster_smoke 150)
versor_slurm_test(trap_stops_cluster trap_stops_cluster 240)

# `versor farm` on the cluster: submit, scancel of one task, recover, merged report, and the
# frames against a local batch (tests/slurm/farm_*.sh).
versor_slurm_test(farm_cluster farm_cluster 300 $<TARGET_FILE:versor>)
