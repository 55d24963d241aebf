# TASK SWITCH: the word flags (Table A-1) at t_k; names[i] has value values[i].
std_msgs/Header header
uint64 frame
string[] names
int32[] values
uint32[] bits             # the I/O-panel bit words (Figs. 8.6/8.7 map in config/flags.yaml)
