# TASK SWITCH (report §8.6): the 37 word flags — 19 of FSPK-I, 18 free for users — with
# their defaults, and the bit <-> word map of an I/O panel. Figs. 8.6/8.7 (the report's bit
# map) are not in the text: this map packs the flags in table order, 16 to a word, into the
# input words SWITCH:0..2 and mirrors them to the lamp words LAMP:0, LAMP:2, LAMP:9
# (docs/flags.md lists what each flag does and how to set it).
fspk:
  MASTER: 1      # 1 cockpit connected, 0 cut off: trim, pulse and zero signals (Table 8.3)
  DRIVE: 0       # motion on (mirrors the clock's mode; read-only)
  VIEW: 1        # visual system forward-motion start (fspk: recorded, no effect)
  EGSG: 1        # all engines running (mirrors the engine section; read-only)
  KICK: 0        # fire the pulse K:PLS (set by cockpit/pulse)
  K:PLS: 0       # pulse kind 1..11 (Table 8.2)
  BEPUP: 0       # stabilizer trailing edge up switch
  BEPDN: 0       # stabilizer trailing edge down switch
  GRNSW: 1       # ground effect on
  FBWSW: 0       # fly-by-wire mode: pilot elevator, aileron, rudder zeroed
  INSTSW: 1      # instrument signals connected
  DROOP: 0       # aileron droop (fspk: recorded, no effect)
  GUST:X: 0      # step gust along body x (magnitude: airframe/wind)
  GUST:Y: 0      # step gust along body z
  GUST:Z: 0      # steady wind and turbulence on
  CALMD: 0       # pen-recorder calibration signal (fspk: recorded, no effect)
  STALL: 1       # stall-test switch: stall warning from alpha_max on
  SCAS: 0        # SCAS inputs summed in (cockpit/engage)
  DCS: 0         # DCS inputs summed in (cockpit/engage)
user: [PCSW, ATSW, ASSW, FPCSW, CCSW, UCSW, PTYPESW, RCSW, BCSW, YDSW, EFSW, DCSLSW, DCSVSW,
       OFFSW, PFRZ, FLAG1, FLAG2, FLAG3]
read_only: [DRIVE, EGSG]
input_words: [SWITCH:0, SWITCH:1, SWITCH:2]
lamp_words: [LAMP:0, LAMP:2, LAMP:9]
