"""The paper's grasp optimisation (step 5): targets, losses, the batched optimiser."""
