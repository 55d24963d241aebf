"""エンジン・モデル部 (engine model, report §7)."""
