"""L6: multi-step pipelines built on the analyses: the aircraft report, the handling-qualities
evaluation, ride and tracking runs, and the demo."""
