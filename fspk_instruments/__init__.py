"""計器信号発生部 (instrument signals, report §9) and the 1942 gyro-horizon model."""
