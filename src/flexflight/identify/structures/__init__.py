"""Model structures for the estimators: linear state-space structures with named parameters,
model-structure files and the nonlinear flexible aircraft as a parameterized model."""
