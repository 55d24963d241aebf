# Table 3.1 of NAL TR-702: every task's input and output variables (入力変数, 出力変数), by
# section, transcribed from the report's text. OCR slips are corrected to Table A-1's symbols
# (BEPOP -> BEPUP, OP:AI -> DP:AI, UVIND -> UWIND, DVIDCS -> DWDCS, NEEDL -> NEEDLE, X0 -> XO,
# ...; docs/report-gaps.md); the report's parenthesised outputs (card inputs read back) are
# outputs. tools/traceability_io.py turns this, config/pool.yaml and `carriers` below into
# docs/traceability.md (its second part): which message field (or service, constant, flag)
# carries each.
tasks:
  MOTION:
    section: airframe
    inputs: ["X", "Y", "Z", "L", "M", "N", "N1", "N2", "N3", "MASS", "IX", "IY", "IZ", "IXZ", "UO", "WO", "DRIVE"]
    outputs: ["AX", "AY", "AZ", "U", "V", "W", "P", "Q", "R", "UD", "VD", "WD", "PD", "QD", "RD"]
  EULER:
    section: airframe
    inputs: ["P", "Q", "R", "CPHI", "SPHI", "CTHE", "STHE", "THEO", "DRIVE"]
    outputs: ["PHI", "THETA", "PSI", "PHID", "THEO", "PSID"]
  DCOSINE:
    section: airframe
    inputs: ["PHI", "THETA", "PSI"]
    outputs: ["L1", "L2", "L3", "M1", "M2", "M3", "N1", "N2", "N3", "CPHI", "SPHI", "CTHE", "STHE", "CPSI", "SPSI"]
  EARTH:
    section: airframe
    inputs: ["L1", "L2", "L3", "M1", "M2", "M3", "N1", "N2", "N3", "U", "V", "W", "XO", "YO", "ZO", "DRIVE", "VIEW"]
    outputs: ["XE", "YE", "ZE", "HG", "XED", "YED", "ZED"]
  AIRFLOW:
    section: airframe
    inputs: ["ZE", "U", "V", "W", "P", "Q", "R", "S", "UWIND", "VWIND", "WWIND", "PWIND", "QWIND", "RWIND"]
    outputs: ["RHO", "UA", "VA", "WA", "PA", "QA", "RA", "TAS", "EAS", "MACH", "QQ", "QS"]
  FLOWANGL:
    section: airframe
    inputs: ["TAS", "UA", "VA", "WA", "PA", "QA", "RA", "MAC", "SPAN", "XCG", "ZCG"]
    outputs: ["ALPH", "BETA", "ALPD", "BETD", "ALPR", "BETR", "PNOR", "QNOR", "RNOR", "ANOR", "BNOR", "CALP", "SALP"]
  AIRFORCE:
    section: airframe
    inputs: ["QS", "CL", "CD", "CM", "CY", "CR", "CN", "CALP", "SALP", "SPAN", "MAC"]
    outputs: ["XA", "YA", "ZA", "LA", "MA", "NA"]
  FORCE:
    section: airframe
    inputs: ["XA", "YA", "ZA", "LA", "MA", "NA", "XG", "YG", "ZG", "LG", "MG", "NG", "XT", "ZT"]
    outputs: ["X", "Y", "Z", "L", "M", "N"]
  TRIM:SET:
    section: airframe
    inputs: ["MASTER", "DRIVE", "WEIT", "QS", "CL", "CD", "CM", "T:MODE", "H:MIN", "U:IC", "P:IC", "X:IC", "Y:IC", "H:IC", "DF:CP", "DS:CP", "DTSCAS", "DFSCAS", "DSSCAS", "DHSCAS", "DESCAS", "DTDCS", "DFDCS", "DSDCS", "DHDCS", "DEDCS"]
    outputs: ["XO", "YO", "ZO", "THEO", "UO", "WO", "DT:TRM", "DH:TRM", "DE:TRM", "DF:TRM", "DS:TRM", "U:BR", "P:BR", "X:BR", "Y:BR", "H:BR", "DF:BR", "DS:BR"]
  WIND:
    section: airframe
    inputs: ["GUST:X", "GUST:Y", "GUST:Z", "DRIVE", "TAS", "ZE", "SPAN", "L1", "L2", "L3", "M1", "M2", "M3", "N1", "N2", "N3"]
    outputs: ["UWIND", "VWIND", "WWIND", "PWIND", "QWIND", "RWIND", "XWIND", "YWIND", "ZWIND", "U:RMS", "G:LVL", "G:VOL", "G:NRTH", "G:DOWN", "G:WEST"]
  MOTION:G:
    section: gear
    inputs: ["ZE", "U", "V", "P", "Q", "R", "XCG", "ZCG", "N1", "N2", "N3", "STEER", "LXGN", "LZGN", "LXGL", "LYGL", "LZGL", "LXGR", "LYGR", "LZGR"]
    outputs: ["DX:N", "DX:L", "DX:R", "CA:N", "CA:L", "CA:R", "HGA"]
  OLEOTIRE:
    section: gear
    inputs: ["HGA", "DX:N", "DX:L", "DX:R", "O:NOSE", "O:MAIN", "T:NOSE", "T:MAIN"]
    outputs: ["FV:NOSE", "FV:LEFT", "FV:RIGHT", "FS:NOSE", "FS:LEFT", "FS:RIGHT", "TIRE:N", "TIRE:L", "TIRE:R", "OLEO:N", "OLEO:L", "OLEO:R"]
  GEAR:
    section: gear
    inputs: ["N1", "N2", "N3", "CTHE", "STHE", "CPHI", "SPHI", "LXGN", "LZGN", "LXGL", "LYGL", "LZGL", "LXGR", "LYGR", "LZGR", "FV:NOSE", "FV:LEFT", "FV:RIGHT", "CA:N", "CA:L", "CA:R", "BRK:L", "BRK:R"]
    outputs: ["XG", "YG", "ZG", "LG", "MG", "NG"]
  AERO:LNG:
    section: aero
    inputs: ["CLWB", "CDWB", "CMWB", "EPWB", "CLDYN", "CMDYN", "CLH", "CDH", "CMH", "CDV", "CLSP", "CDSP", "CMSP", "CDAIL", "CLGE", "CDGE", "CMGE", "EPGE", "CL:", "CD:", "CM:", "CALP", "SALP", "MAC", "XCG", "ZCG"]
    outputs: ["CL", "CD", "CM", "EPS"]
  AERO:LTD:
    section: aero
    inputs: ["CYWB", "CRWB", "CMWB", "CYDYN", "CRDYN", "CNDYN", "CYV", "CRV", "CNV", "CYSP", "CRSP", "CNSP", "CYAIL", "CRAIL", "CNAIL", "CY:", "CR:", "CN:", "CALP", "SALP", "SPAN", "XCG", "ZCG"]
    outputs: ["CY", "CR", "CN"]
  WINGBODY:
    section: aero
    inputs: ["USB", "MACH", "CJ", "CJAE0", "ALPR", "BETR", "AEO", "EGSG"]
    outputs: ["CLWB", "CDWB", "CMWB", "CYWB", "CRWB", "CNWB", "EPWB", "SGMA", "ALPMX"]
  AERO:DYN:
    section: aero
    inputs: ["USB", "MACH", "CJ", "ALPR", "PNOR", "QNOR", "RNOR", "ANOR"]
    outputs: ["CLDYN", "CMDYN", "CYDYN", "CRDYN", "CNDYN"]
  HTAIL:
    section: aero
    inputs: ["USB", "MACH", "CJ", "ALPH", "ALPR", "DALPT", "TAS", "EPS", "QA", "S", "MAC", "SH", "XH", "ZH", "TAIL", "ELV", "J:HRZ"]
    outputs: ["CLH", "CDH", "CMH", "QH", "ALPT"]
  VTAIL:
    section: aero
    inputs: ["USB", "MACH", "CJAE0", "ALPH", "ALPR", "BETA", "BETR", "DBETV", "SGMA", "TAS", "PA", "RA", "RUD", "S", "SPAN", "SV", "XV", "ZV", "J:VRT"]
    outputs: ["CDV", "CYV", "CRV", "CNV", "QV", "BETA"]
  SPOILER:
    section: aero
    inputs: ["USB", "MACH", "ALPR", "SPL", "SPR", "CJL", "CJR"]
    outputs: ["CLSP", "CDSP", "CMSP", "CYSP", "CRSP", "CNSP"]
  AILERON:
    section: aero
    inputs: ["MACH", "CJAE0", "ALPR", "AIL"]
    outputs: ["CDAIL", "CYAIL", "CRAIL", "CNAIL"]
  GROUND:
    section: aero
    inputs: ["HG", "CLWB", "CDWB", "CMWB", "EPWB", "CJ", "ALPR", "MAC", "ZWING", "ZCG", "GRNSW"]
    outputs: ["CLGE", "CDGE", "CMGE", "EPGE"]
  ENGINE:
    section: engine
    inputs: ["DRIVE", "EGSG", "THRLV", "QS", "ZE", "MACH", "INENG", "USB"]
    outputs: ["AEO", "CJ", "CJ:1", "CJ:2", "CJ:3", "CJ:4", "CJAE0", "CJL", "CJR", "THRUST", "TH:1", "TH:2", "TH:3", "TH:4"]
  EFORCE:
    section: engine
    inputs: ["CJ", "THRUST", "QS", "XA", "ZA", "CJBND"]
    outputs: ["XT", "ZT"]
  COCKPIT:
    section: cockpit
    inputs: ["DC:AI", "DW:AI", "DP:AI", "DT:AI", "FP:AI", "DF:AI", "DS:AI", "AT:AI", "RT:AI", "ST:AI", "SWITCH:0", "DC:MAX", "DC:MIN", "DW:MAX", "DP:MAX", "DP:MIN", "DT:MAX", "DT:MIN", "FP:MAX", "FP:MIN", "DS:MAX", "DS:MIN", "DF:MAX", "DF:MIN", "AT:MAX", "RT:MAX", "DE:MAX", "DE:MIN", "DA:MAX", "DR:MAX", "DC:DB", "DW:DB", "DP:DB", "DT:DB", "FP:DB", "DS:DB", "AT:DB", "RT:DB", "R:FLP", "EAS"]
    outputs: ["DC:CP", "DW:CP", "DP:CP", "DT:CP", "FP:CP", "DF:CP", "DS:CP", "AT:CP", "RT:CP", "DE:CP", "DA:CP", "DR:CP", "ST:CP", "BL:CP", "BR:CP", "DE:GR", "DA:GR", "DR:GR"]
  STABIL:
    section: cockpit
    inputs: ["BEPUP", "BEPDN", "TAIL", "DH:MAX", "DH:MIN", "DRIVE"]
    outputs: ["DH:CP"]
  SERVO:
    section: cockpit
    inputs: ["USBO", "ELVO", "AILO", "RUDO", "SPLO", "SPR", "DF:MAX", "DF:MIN", "DS:MAX", "DS:MIN", "DE:MAX", "DE:MIN", "DA:MAX", "DR:MAX", "R:USB", "R:SPL", "R:ELV", "R:AIL", "R:RUD", "R:FLP"]
    outputs: ["USB", "ELV", "AIL", "RUD", "SPL", "SPR"]
  PULSE:
    section: cockpit
    inputs: ["KICK", "K:PLS"]
    outputs: ["DC:PLS", "DW:PLS", "DP:PLS", "DT:PLS", "FP:PLS", "DS:PLS", "DF:PLS", "DH:PLS", "DE:PLS", "DA:PLS", "DR:PLS", "A:PLS", "T:PLS"]
  CONNECTOR:
    section: cockpit
    inputs: ["DC:CP", "DW:CP", "DP:CP", "DT:CP", "FP:CP", "DS:CP", "DF:CP", "DH:CP", "DE:CP", "DA:CP", "DR:CP", "AT:CP", "RT:CP", "ST:CP", "BL:CP", "BR:CP", "DWSCAS", "DTSCAS", "DFSCAS", "DSSCAS", "DHSCAS", "DESCAS", "DASCAS", "DRSCAS", "DWDCS", "DTDCS", "DFDCS", "DSDCS", "DHDCS", "DEDCS", "DADCS", "DRDCS", "DC:PLS", "DW:PLS", "DP:PLS", "DT:PLS", "FP:PLS", "DS:PLS", "DF:PLS", "DH:PLS", "DE:PLS", "DA:PLS", "DR:PLS", "DT:TRM", "DS:TRM", "DH:TRM", "DF:TRM", "DE:TRM", "DC:MAX", "DC:MIN", "DW:MAX", "DP:MAX", "DP:MIN", "DT:MAX", "DT:MIN", "FP:MAX", "FP:MIN", "DS:MAX", "DS:MIN", "DE:GR", "DA:GR", "DR:GR", "MASTER", "DRIVE", "FBWMD"]
    outputs: ["DC:HP", "DW:HP", "DP:HP", "DT:HP", "FP:HP", "DS:HP", "DF:HP", "DH:HP", "DE:HP", "DA:HP", "DR:HP", "AT:HP", "RT:HP", "DC", "DW", "DP", "THRLV", "FPCLV", "SPBLV", "USBO", "TAIL", "ELVO", "AILO", "RUDO", "SPLO", "SPR", "STEER", "BRK:L", "BRK:R", "LAMP:H", "LAMP:E", "LAMP:T"]
  SWITCH:
    section: cockpit
    inputs: ["BUTTON:9", "BUTTON:A", "BUTTON:B", "SWITCH:0", "SWITCH:1", "SWITCH:2", "PCMD", "ATMD", "ASMD", "SPMD", "FPCMD", "CCMD", "PTYPEMD", "RCMD", "BCMD", "YDMD", "EFMD", "FBWMD", "DCSVMD", "DCSLMD", "LAMP:T", "LAMP:H", "LAMP:E", "SCASOFF"]
    outputs: ["LAMP:0", "LAMP:2", "LAMP:9", "LAMP:A", "LAMP:B", "MASTER", "DRIVE", "VIEW", "EGSG", "KICK", "K:PLS", "PCSW", "ATSW", "ASSW", "FPCSW", "CCSW", "UCSW", "PTYPESW", "RCSW", "BCSW", "YDSW", "EFSW", "DCSLSW", "DCSVSW", "OFFSW", "PFRZ", "BEPUP", "BEPDN", "GRNSW", "FBWSW", "INSTSW", "DROOP", "GUST:X", "GUST:Y", "GUST:Z", "CALMD", "STALL", "FLAG1", "FLAG2", "FLAG3", "DUMMY:F", "DUMMY:E", "DUMMY:D", "DUMMY:C", "DUMMY:B", "DUMMY:A", "DUMMY:9", "DUMMY:8", "DUMMY:7", "DUMMY:6", "DUMMY:5", "DUMMY:4", "DUMMY:3", "DUMMY:2", "DUMMY:1", "DUMMY:0"]
  UNIT:CNV:
    section: instruments
    inputs: ["TAS", "EAS", "ZE", "GAM", "ALPH", "BETA", "P", "Q", "R", "PHI", "THETA", "PSI"]
    outputs: ["TAS:KT", "EAS:KT", "ALT:FT", "GAM:DG", "ALP:DG", "BET:DG", "P:DG", "Q:DG", "R:DG", "PHI:DG", "THE:DG", "PSI:DG"]
  ADI:HSI:
    section: instruments
    inputs: ["PHI:DG", "THE:DG", "SPSI", "CPSI", "XE", "YE", "ZE", "XED", "YED", "ZED", "P", "Q", "R", "QD", "RD", "AY", "AZ", "X:CP", "GS:IC", "INSTSW"]
    outputs: ["SINPSI", "COSPSI", "THEADI", "PHIADI", "DEV:GS", "DEV:LC", "DME:AO", "BALLIN", "NEEDLE", "NZ:AO", "GAM", "DIST", "GSLOPE", "DOT:GS", "DOT:LC"]
  FLOW:IND:
    section: instruments
    inputs: ["INSTSW", "DRIVE", "STALL", "EAS:KT", "ALT:FT", "ZO", "ZED", "ALPR", "BET:DG", "GAM:DG", "ALPMX"]
    outputs: ["IAS:IN", "ROC:IN", "ALT:IN", "ALP:IN", "AMX:IN", "BET:IN", "GAM:IN", "VEL:DO"]
  TRIM:IND:
    section: instruments
    inputs: ["TH:1", "TH:2", "TH:3", "TH:4", "SPBLV", "USB", "TAIL", "ELV", "DT:CP", "DE:CP", "DF:CP", "DH:CP", "FV:NOSE", "FV:LEFT", "FV:RIGHT", "UO", "DRIVE", "MASTER", "INSTSW", "U:RMS"]
    outputs: ["PWR:LH", "PWR:RH", "ELV:AO", "STB:AO", "USB:AO", "SPB:AO", "GLMP:N", "GLMP:L", "GLMP:R", "LED:AO", "GRND"]
  VISUAL:
    section: gear
    inputs: ["X:EYE", "Y:EYE", "Z:EYE", "P:EYE", "B:EYE", "D:EYE", "EAS"]
    outputs: ["X:VD", "Y:VD", "Z:VD", "THE:VD", "PHI:VD", "PSI:VD"]
  EYEPOINT:
    section: gear
    inputs: ["XE", "YE", "ZE", "THE:DG", "PHI:DG", "PSI:DG", "L1", "L2", "L3", "M1", "M2", "M3", "N1", "N2", "N3", "X:CP", "Y:CP", "Z:CP"]
    outputs: ["X:EYE", "Y:EYE", "Z:EYE", "P:EYE", "B:EYE", "D:EYE"]

# Variables that config/pool.yaml does not carry as a per-frame field (not in Table A-1, or
# `field: null` there) and are not aircraft constants or flags: what carries each in fspk.
carriers:
  # TASK COCKPIT's analog inputs (Table 8.1): the pilot's message
  "DC:AI": "cockpit/pilot.column"
  "DW:AI": "cockpit/pilot.wheel"
  "DP:AI": "cockpit/pilot.pedal"
  "DT:AI": "cockpit/pilot.throttle"
  "FP:AI": "cockpit/pilot.fpc"
  "DF:AI": "cockpit/pilot.flap_lever"
  "DS:AI": "cockpit/pilot.speedbrake"
  "AT:AI": "cockpit/pilot.aileron_trim"
  "RT:AI": "cockpit/pilot.rudder_trim"
  "ST:AI": "cockpit/pilot.steering"
  "SWITCH:0": "cockpit/pilot.switch_words[0] (bits 12, 13 the brakes: brake_right, brake_left)"
  "SWITCH:1": "cockpit/pilot.switch_words[1]"
  "SWITCH:2": "cockpit/pilot.switch_words[2]"
  # the processed cockpit signals
  "DC:CP": "cockpit/controls.column_cp_deg"
  "DW:CP": "cockpit/controls.wheel_cp_deg"
  "DP:CP": "cockpit/controls.pedal_cp_cm"
  "DT:CP": "cockpit/controls.throttle_cp_pct"
  "FP:CP": "cockpit/controls.fpc_deg (the FPC lever, processed)"
  "DF:CP": "cockpit/controls.flap_cp_deg"
  "DS:CP": "cockpit/controls.speedbrake_cp_deg"
  "DE:CP": "cockpit/controls.elevator_cp_deg"
  "DA:CP": "cockpit/controls.aileron_gear x wheel_cp_deg (not a field of its own)"
  "DR:CP": "cockpit/controls.rudder_gear x pedal_cp_cm (not a field of its own)"
  "AT:CP": "inside COCKPIT -> CONNECTOR (the aileron trim's share of cockpit/controls.aileron)"
  "RT:CP": "inside COCKPIT -> CONNECTOR (the rudder trim's share of cockpit/controls.rudder)"
  "ST:CP": "cockpit/controls.steering (connected)"
  "BL:CP": "cockpit/controls.brake_left (connected)"
  "BR:CP": "cockpit/controls.brake_right (connected)"
  # CONNECTOR's levers after the cut-off (Table 8.3) and SERVO's commands before the rate limit
  "DC:HP": "cockpit/controls.column_deg"
  "DW:HP": "cockpit/controls.wheel_deg"
  "DP:HP": "cockpit/controls.pedal_cm"
  "DT:HP": "cockpit/controls.throttle_pct"
  "FP:HP": "cockpit/controls.fpc_deg"
  "DS:HP": "cockpit/controls.speedbrake_deg"
  "DF:HP": "inside CONNECTOR (the flap lever's angle before SERVO)"
  "DH:HP": "cockpit/controls.stabilizer"
  "DE:HP": "inside CONNECTOR (the elevator before SERVO)"
  "DA:HP": "inside CONNECTOR (the aileron before SERVO)"
  "DR:HP": "inside CONNECTOR (the rudder before SERVO)"
  "AT:HP": "inside CONNECTOR"
  "RT:HP": "inside CONNECTOR"
  "USBO": "inside CONNECTOR -> SERVO (flap command; after SERVO cockpit/controls.flap)"
  "ELVO": "inside CONNECTOR -> SERVO (after SERVO cockpit/controls.elevator)"
  "AILO": "inside CONNECTOR -> SERVO (after SERVO cockpit/controls.aileron)"
  "RUDO": "inside CONNECTOR -> SERVO (after SERVO cockpit/controls.rudder)"
  "SPLO": "inside CONNECTOR -> SERVO (after SERVO cockpit/controls.spoiler_left)"
  # TASK PULSE (Table 8.2): each lever's pulse signal is summed in CONNECTOR
  "A:PLS": "cockpit/pulse service, amplitude (kept as A:PLS for KICK)"
  "T:PLS": "cockpit/pulse service, width_s (kept as T:PLS for KICK)"
  "DC:PLS": "inside PULSE -> CONNECTOR (in cockpit/controls.column_deg)"
  "DW:PLS": "inside PULSE -> CONNECTOR (in cockpit/controls.wheel_deg)"
  "DP:PLS": "inside PULSE -> CONNECTOR (in cockpit/controls.pedal_cm)"
  "DT:PLS": "inside PULSE -> CONNECTOR (in cockpit/controls.throttle_pct)"
  "FP:PLS": "inside PULSE -> CONNECTOR (in cockpit/controls.fpc_deg)"
  "DS:PLS": "inside PULSE -> CONNECTOR (in cockpit/controls.speedbrake_deg)"
  "DF:PLS": "inside PULSE -> CONNECTOR (in cockpit/controls.flap)"
  "DH:PLS": "inside PULSE -> CONNECTOR (in cockpit/controls.stabilizer)"
  "DE:PLS": "inside PULSE -> CONNECTOR (in cockpit/controls.elevator)"
  "DA:PLS": "inside PULSE -> CONNECTOR (in cockpit/controls.aileron)"
  "DR:PLS": "inside PULSE -> CONNECTOR (in cockpit/controls.rudder)"
  # the automatic flight control signals (Table 8.4)
  "DWSCAS": "autopilot/scas.wheel_deg"
  "DTSCAS": "autopilot/scas.throttle_pct"
  "DFSCAS": "autopilot/scas.flap"
  "DSSCAS": "autopilot/scas.spoiler"
  "DHSCAS": "autopilot/scas.stabilizer"
  "DESCAS": "autopilot/scas.elevator"
  "DASCAS": "autopilot/scas.aileron"
  "DRSCAS": "autopilot/scas.rudder"
  "DWDCS": "autopilot/dcs.wheel_deg"
  "DTDCS": "autopilot/dcs.throttle_pct"
  "DFDCS": "autopilot/dcs.flap"
  "DSDCS": "autopilot/dcs.spoiler"
  "DHDCS": "autopilot/dcs.stabilizer"
  "DEDCS": "autopilot/dcs.elevator"
  "DADCS": "autopilot/dcs.aileron"
  "DRDCS": "autopilot/dcs.rudder"
  # SWITCH's mode-switch inputs and buttons: a panel's bit words (fspk reads them as flags)
  "PCMD": "cockpit/pilot.switch_words (the user switch PCSW)"
  "ATMD": "cockpit/pilot.switch_words (ATSW)"
  "ASMD": "cockpit/pilot.switch_words (ASSW)"
  "SPMD": "cockpit/pilot.switch_words (SPSW)"
  "FPCMD": "cockpit/pilot.switch_words (FPCSW)"
  "CCMD": "cockpit/pilot.switch_words (CCSW)"
  "PTYPEMD": "cockpit/pilot.switch_words (PTYPESW)"
  "RCMD": "cockpit/pilot.switch_words (RCSW)"
  "BCMD": "cockpit/pilot.switch_words (BCSW)"
  "YDMD": "cockpit/pilot.switch_words (YDSW)"
  "EFMD": "cockpit/pilot.switch_words (EFSW)"
  "FBWMD": "cockpit/pilot.switch_words (FBWSW)"
  "DCSVMD": "cockpit/pilot.switch_words (DCSVSW)"
  "DCSLMD": "cockpit/pilot.switch_words (DCSLSW)"
  "BUTTON:9": "cockpit/pilot.switch_words (a panel's push buttons: the words' flags)"
  "BUTTON:A": "cockpit/pilot.switch_words"
  "BUTTON:B": "cockpit/pilot.switch_words"
  "SCASOFF": "cockpit/flags.lamp_a bit 3"
  "LAMP:T": "cockpit/controls.lamp_throttle; cockpit/flags.lamp_a bit 0"
  "LAMP:H": "cockpit/controls.lamp_stabilizer; cockpit/flags.lamp_a bit 1"
  "LAMP:E": "cockpit/controls.lamp_elevator; cockpit/flags.lamp_a bit 2"
  "LAMP:0": "cockpit/flags.bits[0]"
  "LAMP:2": "cockpit/flags.bits[1]"
  "LAMP:9": "cockpit/flags.bits[2]"
  "LAMP:A": "cockpit/flags.lamp_a"
  "LAMP:B": "cockpit/flags.lamp_b"
  "OFFSW": "not in fspk's flags (Table 3.1 names it, Table A-1 does not; config/flags.yaml)"
  "PFRZ": "not in fspk's flags (Table 3.1 names it, Table A-1 does not; config/flags.yaml)"
  "DUMMY:0": "SWITCH's spare flags (no meaning in the report; not carried)"
  "DUMMY:1": "SWITCH's spare flags"
  "DUMMY:2": "SWITCH's spare flags"
  "DUMMY:3": "SWITCH's spare flags"
  "DUMMY:4": "SWITCH's spare flags"
  "DUMMY:5": "SWITCH's spare flags"
  "DUMMY:6": "SWITCH's spare flags"
  "DUMMY:7": "SWITCH's spare flags"
  "DUMMY:8": "SWITCH's spare flags"
  "DUMMY:9": "SWITCH's spare flags"
  "DUMMY:A": "SWITCH's spare flags"
  "DUMMY:B": "SWITCH's spare flags"
  "DUMMY:C": "SWITCH's spare flags"
  "DUMMY:D": "SWITCH's spare flags"
  "DUMMY:E": "SWITCH's spare flags"
  "DUMMY:F": "SWITCH's spare flags"
  # TRIM:SET's card inputs (Fig. 4.6) and their read-back
  "U:IC": "airframe/trim service tas_kt; scenario initial.tas_kt"
  "P:IC": "airframe/trim service gamma_deg; scenario initial.gamma_deg"
  "X:IC": "airframe/trim service x0_nm; scenario initial.x0_nm"
  "Y:IC": "airframe/trim service y0_m; scenario initial.y0_m"
  "H:IC": "airframe/trim service h0_ft; scenario initial.h0_ft"
  "U:BR": "run_config (the scenario's initial.tas_kt, recorded in the bag)"
  "P:BR": "run_config (initial.gamma_deg)"
  "X:BR": "run_config (initial.x0_nm)"
  "Y:BR": "run_config (initial.y0_m)"
  "H:BR": "run_config (initial.h0_ft)"
  "DF:BR": "run_config (initial.flap_deg); airframe/trim.flap"
  "DS:BR": "run_config (initial.spoiler_deg); airframe/trim.spoiler"
  # WIND's settings (Table 3.4)
  "G:LVL": "airframe/wind service gust_kt"
  "G:VOL": "airframe/wind service sigma_u"
  "G:NRTH": "airframe/wind service north_kt"
  "G:WEST": "airframe/wind service west_kt"
  "G:DOWN": "airframe/wind service down_kt"
  # DCOSINE's trigonometric values (computed where used)
  "CPHI": "inside DCOSINE -> EULER, GEAR (from airframe/state.phi)"
  "SPHI": "inside DCOSINE -> EULER, GEAR (from airframe/state.phi)"
  "CTHE": "inside DCOSINE -> EULER, GEAR (from airframe/state.theta)"
  "STHE": "inside DCOSINE -> EULER, GEAR (from airframe/state.theta)"
  "CPSI": "inside DCOSINE -> ADI:HSI (instruments/signals.cos_psi)"
  "SPSI": "inside DCOSINE -> ADI:HSI (instruments/signals.sin_psi)"
  # the aerodynamic user terms and the tails' delays
  "CL:": "aero/user_terms.d_c_l"
  "CD:": "aero/user_terms.d_c_d"
  "CM:": "aero/user_terms.d_c_m"
  "CY:": "aero/user_terms.d_c_y"
  "CR:": "aero/user_terms.d_c_roll"
  "CN:": "aero/user_terms.d_c_n"
  "DALPT": "inside HTAIL (the downwash lag, fspk_aero/delay.py)"
  "DBETV": "inside VTAIL (the sidewash lag, fspk_aero/delay.py)"
  # ENGINE's failure inputs
  "INENG": "engine/failure service engine (the failed engine's number)"
  "EGSG": "engine/failure service fail (WINGBODY: engine/outputs.k_ef, running); SWITCH reports it in cockpit/flags.values[EGSG]"
  # the instruments' analog outputs (instruments/signals.analog, named by analog_names)
  "THEADI": "instruments/signals.analog[THEADI]; adi_pitch_deg"
  "PHIADI": "instruments/signals.analog[PHIADI]; adi_bank_deg"
  "DEV:GS": "instruments/signals.analog[DEV:GS]; gs_dots"
  "DEV:LC": "instruments/signals.analog[DEV:LC]; loc_dots"
  "DME:AO": "instruments/signals.analog[DME:AO]; distance_nm"
  "BALLIN": "instruments/signals.analog[BALLIN]; ball_angle"
  "NEEDLE": "instruments/signals.analog[NEEDLE]; turn_needle"
  "NZ:AO": "instruments/signals.analog[NZ:AO]; n_z"
  "IAS:IN": "instruments/signals.analog[IAS:IN]; ias_kt"
  "ROC:IN": "instruments/signals.analog[ROC:IN]; roc_ft_min"
  "ALT:IN": "instruments/signals.analog[ALT:IN]; alt_ind_ft"
  "ALP:IN": "instruments/signals.analog[ALP:IN]; alpha_ind_deg"
  "AMX:IN": "instruments/signals.analog[AMX:IN]; alpha_max_ind_deg"
  "BET:IN": "instruments/signals.analog[BET:IN]; beta_ind_deg"
  "GAM:IN": "instruments/signals.analog[GAM:IN]; gamma_ind_deg"
  "VEL:DO": "instruments/signals.ias_digital_kt"
  "PWR:LH": "instruments/signals.analog[PWR:LH]; power_left"
  "PWR:RH": "instruments/signals.analog[PWR:RH]; power_right"
  "ELV:AO": "instruments/signals.analog[ELV:AO]; elevator_deg"
  "STB:AO": "instruments/signals.analog[STB:AO]; stabilizer_deg"
  "USB:AO": "instruments/signals.analog[USB:AO]; flap_deg"
  "SPB:AO": "instruments/signals.analog[SPB:AO]; spoiler_deg"
  "GLMP:N": "instruments/signals.gear_lamp[0]"
  "GLMP:L": "instruments/signals.gear_lamp[1]"
  "GLMP:R": "instruments/signals.gear_lamp[2]"
  "LED:AO": "instruments/signals.analog[LED:AO]; led_ao"
  "GRND": "instruments/signals.ground"
  "GS:IC": "config/instruments.yaml glide_slope_deg; scenario instruments.glide_slope_deg"
