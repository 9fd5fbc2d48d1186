// An LD_PRELOAD shim for the local Slurm cluster of the tests (local_cluster.sh): gethostname()
// answers "localhost". With CommunicationParameters=NoInAddrAny, Slurm 22.05 binds slurmctld and
// slurmd to the address the machine's own name resolves to (slurm_setup_addr), not to NodeAddr
// or the SlurmctldHost address; in a container that name maps to the container's network
// address, so without this the cluster would listen on the network (and the clients, which
// talk to 127.0.0.1, would not reach it). Only the daemons and their slurmstepd load it.
#include <cerrno>
#include <cstddef>
#include <cstring>

namespace {
constexpr char kLoopbackName[] = "localhost";
}

/// The name of this machine, as every Slurm daemon of the local cluster sees it.
extern "C" int gethostname(char* name, std::size_t length) {
    if (length < sizeof kLoopbackName) {
        errno = ENAMETOOLONG;
        return -1;
    }
    std::memcpy(name, kLoopbackName, sizeof kLoopbackName);
    return 0;
}
