# Something applied at a frame: a service command, a scenario event, a rejected input.
# Recorded so that a run can be replayed (fspk replay --inputs).
std_msgs/Header header
uint64 frame              # frame at which it took effect
uint32 run                # the run it belongs to (Frame.run): a reader takes only its own run's
string source             # node that applied it
string kind               # e.g. "flags", "pulse", "engine_failure", "wind", "engage", "reject"
string detail             # JSON object with the arguments
