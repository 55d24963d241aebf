# TASK SWITCH (report §8.6): the word flags and their I/O-panel bit words.
#
# `report`: Table A-1's 37 flags of TASK SWITCH, in its order, with their defaults. §8.6 says
# 19 are FSPK-I's own and 18 free for users; Table A-1 describes 20 and brackets 17 as user
# switch signals (`user`, below) — the ▼ marks of Fig. 8.6 that would settle the one flag are
# not in the text (docs/report-gaps.md). Table 3.1's SWITCH row names OFFSW and PFRZ where
# Table A-1 has SPSW, TMRET, FELUP, FELDN; Table A-1 is the pool's list and is kept.
# `fspk`: fspk's own flags beside the report's (not in Table A-1).
# Figs. 8.6/8.7 (the bit map) are not in the text either: flags are packed in this order, 16
# to a word, into the input words SWITCH:0..2, skipping SWITCH:0 bits 12 and 13 (Table 8.1:
# the right and left main-wheel brakes); the lamp words LAMP:0, LAMP:2, LAMP:9 mirror them
# (docs/flags.md lists what each flag does and how to set it).
report:
  MASTER: 1      # 1 cockpit connected, 0 cut off: trim, pulse and zero signals (Table 8.3)
  DRIVE: 0       # motion on (the clock's mode; read-only)
  VIEW: 1        # forward motion (X_E, Y_E) computed; 0 holds the aircraft's position (EARTH)
  EGSG: 1        # every engine running (the engine section's state; read-only)
  KICK: 0        # fire the pulse K:PLS with A:PLS, T:PLS (set_flags or cockpit/pulse)
  K:PLS: 0       # pulse kind 1..11 (Table 8.2)
  PCSW: 0        # PCSW .. DCSVSW: user switch signals (Table A-1)
  ATSW: 0
  ASSW: 0
  SPSW: 0
  FPCSW: 0
  CCSW: 0
  UCSW: 0
  PTYPESW: 0
  RCSW: 0
  BCSW: 0
  YDSW: 0
  EFSW: 0
  DCSLSW: 0
  DCSVSW: 0
  TMRET: 0       # feel-trim motor lock released (the cockpit's answer to TMULK)
  FELUP: 0       # feel-trim up switch (column neutral aft: nose up)
  FELDN: 0       # feel-trim down switch
  BEPUP: 0       # stabilizer trailing edge up switch
  BEPDN: 0       # stabilizer trailing edge down switch
  GRNSW: 1       # ground effect on
  FBWSW: 0       # fly-by-wire mode: the pilot's elevator, aileron, rudder deflections zeroed
  INSTSW: 1      # instrument signals connected
  DROOP: 0       # aileron droop (fspk: recorded, no effect: the data have no droop)
  GUST:X: 0      # step gust along body x (magnitude: airframe/wind)
  GUST:Y: 0      # step gust along body z
  GUST:Z: 0      # steady wind and turbulence on
  CALMD: 0       # pen-recorder calibration signal (fspk: recorded, no recorder to drive)
  STALL: 1       # stall-test switch: stall warning from alpha_max on
  FLAG1: 0       # FLAG1 .. FLAG3: user flags
  FLAG2: 0
  FLAG3: 0
user: [PCSW, ATSW, ASSW, SPSW, FPCSW, CCSW, UCSW, PTYPESW, RCSW, BCSW, YDSW, EFSW, DCSLSW,
       DCSVSW, FLAG1, FLAG2, FLAG3]
fspk:
  SCAS: 0        # SCAS inputs summed in (cockpit/engage)
  DCS: 0         # DCS inputs summed in (cockpit/engage)
  TMFWD: 0       # STABIL's feel-trim motor commands to the cockpit (Table A-1 variables):
  TMULK: 0       #   drive forward (column neutral forward), unlock request,
  TMON: 0        #   motor on
read_only: [DRIVE, EGSG, TMFWD, TMULK, TMON]
reserved_bits: [[0, 12], [0, 13]]     # SWITCH:0 #12, #13: the brakes (Table 8.1)
input_words: [SWITCH:0, SWITCH:1, SWITCH:2]
lamp_words: [LAMP:0, LAMP:2, LAMP:9]
