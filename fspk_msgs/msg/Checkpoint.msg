# A participant's state at the end of frame k, sent to the clock with policy hold only, so
# that the participant can be restarted and rejoin the running frame (docs/reliability.md).
uint64 frame              # k
uint32 run                # the run it belongs to (Frame.run)
string participant        # roster name
uint8[] state             # opaque to the clock: the participant's pickled state
