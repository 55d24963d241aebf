"""The `fspk` command line and what its subcommands run: scenarios, runs, batches, replay,
trim, checks, analysis and plots. The top layer: it may import everything."""
