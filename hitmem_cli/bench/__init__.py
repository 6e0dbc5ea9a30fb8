"""The Dyna benchmark: task files, episodes, the expert, metrics and runs. Reads ground truth for the verdict."""
