# The clock's roster: participants whose Done the clock waits for (latched, transient local).
std_msgs/Header header
uint64 frame              # first frame this roster applies to
string[] participants
