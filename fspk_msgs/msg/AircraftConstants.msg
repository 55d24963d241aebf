# 機体定数発生部 (TASK AIRPLANE, §11): the aircraft constants, latched (transient local).
# SI; names[i] / values[i] hold every constant by its fspk key (config/aircraft/NAME/constants.yaml).
std_msgs/Header header
uint32 run                # the run these constants are for (Frame.run)
string aircraft
string source             # file the constants came from
string[] names
float64[] values
