"""模擬視界信号発生部 (out-of-the-window view signals, report §10)."""
