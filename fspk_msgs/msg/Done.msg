# A participant has published every output of frame k (DESIGN §2, step 2).
std_msgs/Header header
uint64 frame              # k
uint32 run                # the run it belongs to (Frame.run of the frame it answers)
string participant        # roster name
float64 compute_s         # wall-clock time spent computing this frame [s]
uint32 overflows          # fixed-point overflows counted in this frame's outputs
string error              # non-empty: the participant cannot go on (names the reason)
string end                # non-empty: the flight ends with this frame (a crash, named);
                          # the clock completes the frames in flight and stops
