"""The input readers and the output writer of tools/replay (tools/replay_io/*.py)."""
