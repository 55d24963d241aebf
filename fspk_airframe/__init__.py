"""機体運動計算部 (airframe motion, report §4) and 機体定数発生部 (airframe constants, §11)."""
