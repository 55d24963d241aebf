# The clock's roster: participants whose Done the clock waits for (latched, transient local).
# provides[i] lists, comma-separated, the topics participants[i] publishes, so that a section
# knows from which frame an optional input (autopilot, user aero terms) is live.
std_msgs/Header header
uint64 frame              # first frame this roster applies to
uint32 run                # the run's identity (Frame.run): a participant follows one run's roster
string[] participants
string[] provides
bool checkpoint           # policy hold: send a Checkpoint after every frame
uint32 version            # 1, 2, ...: each join or leave publishes the next
bool end                  # the run is over (no frame follows): participants exit
string reason             # with end: why ("completed", a crash, an error)
