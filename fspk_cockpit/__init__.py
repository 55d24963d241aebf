"""コクピット信号処理部 (cockpit signal processing, report §8)."""
