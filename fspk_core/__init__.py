"""fspk_core: what every FSPK-I section shares, in sub-packages by layer (lowest first):
numerics, contract, data, runtime, recording, testing, commands (docs/architecture.md)."""
