"""空力モデル部 (aerodynamic model, report §6)."""
