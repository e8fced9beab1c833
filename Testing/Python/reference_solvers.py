"""SCIP (pyscipopt) and Gurobi (gurobipy) on an LP file, for the cross-check test and the benchmark. Each
returns a dict: proven, status ("optimal", "infeasible" or "limit"), objective (None without a solution),
bound, solution (name -> value), seconds; gurobi() returns None over its licence's 200 variables."""
import time


def scip(path, seconds):
    import pyscipopt
    m = pyscipopt.Model()
    m.hideOutput()
    m.readProblem(path)
    m.setParam("limits/gap", 0.0)
    m.setParam("limits/time", seconds)
    start = time.perf_counter()
    m.optimize()
    elapsed = time.perf_counter() - start
    status = {"optimal": "optimal", "infeasible": "infeasible"}.get(m.getStatus(), "limit")
    best = m.getBestSol() if m.getNSols() > 0 else None
    return {"proven": status != "limit", "status": status, "objective": m.getObjVal() if best is not None else None,
            "bound": m.getDualbound(), "solution": {v.name: best[v] for v in m.getVars()} if best is not None else {},
            "seconds": elapsed}


def gurobi(path, seconds):
    import gurobipy
    env = gurobipy.Env(empty=True)
    env.setParam("OutputFlag", 0)
    env.start()
    m = gurobipy.read(path, env)
    if m.NumVars > 200:
        return None
    m.setParam("MIPGap", 0.0)
    m.setParam("TimeLimit", seconds)
    start = time.perf_counter()
    m.optimize()
    elapsed = time.perf_counter() - start
    status = {2: "optimal", 3: "infeasible"}.get(m.Status, "limit")
    has = m.SolCount > 0
    return {"proven": status != "limit", "status": status, "objective": m.ObjVal if has else None,
            "bound": m.ObjBound if has or m.Status == 2 else None,
            "solution": {v.VarName: v.X for v in m.getVars()} if has else {}, "seconds": elapsed}


def scip_objective_of(path, solution):
    """SCIP's own reading of the model with every variable fixed to `solution`: (feasible, objective)."""
    import pyscipopt
    m = pyscipopt.Model()
    m.hideOutput()
    m.readProblem(path)
    for v in m.getVars():
        if v.name in solution:
            m.chgVarLb(v, solution[v.name])
            m.chgVarUb(v, solution[v.name])
    m.optimize()
    return m.getStatus() == "optimal", (m.getObjVal() if m.getNSols() else None)
