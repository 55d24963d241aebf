"""脚運動計算部 (landing gear, report §5)."""
