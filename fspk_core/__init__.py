"""fspk_core: what every FSPK-I section shares (frame protocol, clock, section runtime,
fixed-point pool, tables, integrators, aircraft data, launcher, CLI, bags)."""
