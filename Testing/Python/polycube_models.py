"""Random models shaped like the alignment model (thesis 4.3), written as CPLEX LP text.

Per axis: plane variables with targets (shape term, weight alpha * corners on the plane), chains of
"length >= 1" difference rows between planes in target order, some equalities (already aligned pairs),
beta-weighted pair terms between nearby planes (alignment attempts), and half-space rows with small integer
directions coupling one x, y and z plane (the anti-collapse rows), placed so the rounded targets satisfy them.
"""
import random


def polycube_like_lp(seed, planes_per_axis=60, pairs=40, coupling=30, alpha=0.1, beta=1.0):
    rng = random.Random(seed)
    names, targets, rows, pair_terms = [], {}, [], []
    axes = []
    for axis in "xyz":
        values = sorted(rng.uniform(0, planes_per_axis * 0.8) for _ in range(planes_per_axis))
        ids = []
        for k, t in enumerate(values):
            name = "%s%d" % (axis, k)
            names.append(name)
            targets[name] = (alpha * rng.randint(2, 6), t)
            ids.append(name)
        axes.append(ids)
        # chains of "length >= 1" between planes whose targets are >= 0.9 apart
        for k in range(len(ids) - 1):
            for j in range(k + 1, min(len(ids), k + 4)):
                if values[j] - values[k] >= 0.9 and rng.random() < 0.5:
                    rows.append(("len_%s_%s" % (ids[k], ids[j]), [(1, ids[j]), (-1, ids[k])], ">=", 1))
        for _ in range(planes_per_axis // 15):
            k = rng.randrange(len(ids) - 1)
            if abs(values[k + 1] - values[k]) < 0.3:
                rows.append(("eq_%s_%s" % (ids[k], ids[k + 1]), [(1, ids[k]), (-1, ids[k + 1])], "=", 0))
        for _ in range(pairs // 3):
            k = rng.randrange(len(ids) - 1)
            pair_terms.append((beta, ids[k], ids[k + 1]))
    for r in range(coupling):
        a, b, c = (rng.choice(ids) for ids in axes)
        d = [rng.randint(-4, 4) or 1 for _ in range(3)]
        point = [round(targets[v][1]) for v in (a, b, c)]
        rhs = sum(di * pi for di, pi in zip(d, point)) + rng.randint(0, 3)
        rows.append(("half_%d" % r, [(d[0], a), (d[1], b), (d[2], c)], "<=", rhs))
    return to_lp(names, targets, pair_terms, rows, planes_per_axis)


def to_lp(names, targets, pair_terms, rows, box):
    lin, quad, const = {}, {}, 0.0
    for v, (w, t) in targets.items():
        quad[(v, v)] = quad.get((v, v), 0.0) + 2 * w
        lin[v] = lin.get(v, 0.0) - 2 * w * t
        const += w * t * t
    for w, i, j in pair_terms:
        quad[(i, i)] = quad.get((i, i), 0.0) + 2 * w
        quad[(j, j)] = quad.get((j, j), 0.0) + 2 * w
        key = tuple(sorted((i, j)))
        quad[key] = quad.get(key, 0.0) - 4 * w
    out = ["\\ polycube-like test model", "Minimize", " obj:"]
    terms = ["%+.17g %s" % (c, v) for v, c in sorted(lin.items())] + ["%+.17g __constant" % const]
    qterms = []
    for (i, j), c in sorted(quad.items()):
        qterms.append("%+.17g %s ^2" % (c, i) if i == j else "%+.17g %s * %s" % (c, i, j))
    out.append("  " + "\n  ".join(terms) + "\n  + [ " + "\n  ".join(qterms) + " ] / 2")
    out.append("Subject To")
    for name, coefs, sense, rhs in rows:
        out.append(" %s: %s %s %d" % (name, " ".join("%+d %s" % (c, v) for c, v in coefs), sense, rhs))
    out.append("Bounds")
    for v in names:
        out.append(" %d <= %s <= %d" % (-2 * box, v, 3 * box))
    out.append(" __constant = 1")
    out.append("Generals")
    out.append(" " + " ".join(names + ["__constant"]))
    out.append("End")
    return "\n".join(out) + "\n"
