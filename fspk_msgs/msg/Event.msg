# Something applied at a frame: a service command, a scenario event, a rejected input.
# Recorded so that a run can be replayed (fspk replay --inputs).
std_msgs/Header header
uint64 frame              # frame at which it took effect
string source             # node that applied it
string kind               # e.g. "flags", "pulse", "engine_failure", "wind", "engage", "reject"
string detail             # JSON object with the arguments
