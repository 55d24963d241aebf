# One frame tick of the lockstep clock (DESIGN §2). Frame k covers t_k = k * dt.
# The report's DRIVE flag is the mode: INIT = DRIVE 0, RUN = DRIVE 1; HOLD freezes integration.
uint8 MODE_INIT=0
uint8 MODE_RUN=1
uint8 MODE_HOLD=2

std_msgs/Header header    # stamp = t_k (simulated), frame_id = ""
uint64 frame              # k
uint32 run                # the run's identity (run_config run_id): a participant takes
                          # only the frames, rosters and inputs of its own run
float64 t                 # t_k [s]
float64 dt                # frame period [s] (report: delta t)
uint8 mode                # MODE_* (report: DRIVE)
bool fixed_point          # quantize pool variables as the M-70 would (DESIGN §3)
uint64 run_frame          # frames since the first RUN frame (0 during INIT)
uint32 roster_version     # the roster this frame is computed with (Roster.version): a
                          # participant holds the tick until it has seen that roster
