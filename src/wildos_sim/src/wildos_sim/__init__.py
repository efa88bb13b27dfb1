"""The simulator's Python tools: mission_batch (worlds x planners x seeds, mean +- 95 % CI)."""
