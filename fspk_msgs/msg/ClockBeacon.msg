# A clock's claim on its namespace, latched (transient local, depth 1) on <ns>/clock/beacon
# and republished every 0.25 s of wall time: before a run publishes anything it listens for
# another live clock on its domain and namespace and refuses to start if one is there
# (docs/frame-protocol.md, "One graph a namespace"). A killed clock sends no beacon: its
# lingering DDS participant cannot block the next run.
std_msgs/Header header    # stamp = wall time of this beacon (not simulated time)
uint32 run                # the run's identity (run_config run_id)
string state              # "claiming" while it listens, "running" once it flies
float64 claimed_unix_s    # wall time the claim began [s since the epoch]: the tie-break
string host               # host name of the clock's process
int32 pid                 # its process id
string scenario           # what it flies (scenario file, or the test's name)
uint64 frame              # the next frame it ticks
float64 t                 # simulated time of that frame [s]
