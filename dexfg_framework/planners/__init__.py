"""Grasp planners (plugins): DexFG's optimisation and the paper's baselines."""
from dexfg_framework.planners.base import PlannedGrasp, Planner, PlanProblem
from dexfg_framework.planners.contactgrasp import ContactGraspPlanner
from dexfg_framework.planners.dexfg import DexFGPlanner
from dexfg_framework.planners.dexpilot import DexPilotPlanner
from dexfg_framework.planners.graspit import GraspItPlanner

BUILTIN_PLANNERS = [DexFGPlanner, DexPilotPlanner, GraspItPlanner, ContactGraspPlanner]

__all__ = ["BUILTIN_PLANNERS", "ContactGraspPlanner", "DexFGPlanner", "DexPilotPlanner", "GraspItPlanner",
           "PlanProblem", "PlannedGrasp", "Planner"]
