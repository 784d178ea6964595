"""The fruit-detection table of a seeded detection sweep (fruit_detection_table.md)."""
import math
import os

from .vocabulary import number, parameter


T95 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
       2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042)  # as app/sweep.cc


def mean_ci(values):
    """Mean and the two-sided 95 % Student-t half-width (None for fewer than two values)."""
    values = [v for v in values if v is not None]
    if not values:
        return None, None
    m = sum(values) / len(values)
    if len(values) < 2:
        return m, None
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))
    return m, (T95[len(values) - 2] if len(values) - 1 <= len(T95) else 1.96) * sd / math.sqrt(len(values))


def fmt_ci(m, ci):
    if m is None:
        return "—"
    text = f"{m:.3f}".replace("-0.000", "0.000")  # a sum that rounds to zero from below
    return text if ci is None else f"{text} ± {ci:.3f}"


def fruit_table_row(cell, detector, lighting, cls):
    """One line of the table: a detector's P, R, F1 in a lighting and class, beside chance's."""
    col = f"detection.{detector}.{lighting}.{cls}"
    chance = f"detection.chance_{detector}.{lighting}.{cls}"

    def get(r, c):
        return number(r.get(c, ""))
    p, r_, f1, cf1 = ([get(x, col + ".precision") for x in cell], [get(x, col + ".recall") for x in cell],
                      [get(x, col + ".f1") for x in cell], [get(x, chance + ".f1") for x in cell])
    margin = [a - b for a, b in zip(f1, cf1) if a is not None and b is not None]
    mm, mci = mean_ci(margin)
    beats = "—" if mm is None or mci is None else ("yes" if mm - mci > 0 else "no")
    visible = sum(int(get(x, col + ".visible") or 0) for x in cell)
    return (f"| {detector} | {lighting} | {cls} | {len(cell)} | {visible} | {fmt_ci(*mean_ci(p))} | "
            f"{fmt_ci(*mean_ci(r_))} | {fmt_ci(*mean_ci(f1))} | {fmt_ci(*mean_ci(cf1))} | {fmt_ci(mm, mci)} | "
            f"{sum(m > 0 for m in margin)}/{len(margin)} | {beats} |")


def fruit_detection_table(folder, rows, params, out_dir):
    """fruit_detection_table.md: per detector, lighting and class, P, R and F1 as mean ± 95 % over the
    seeds, chance's beside them, and the F1 margin over chance paired by seed; a detector beats chance
    in a cell when the margin's interval lies above 0."""
    lighting_param = "grove.light.sun_azimuth_deg"
    if "seed" not in params or "detection.shape.all.f1" not in rows[0]:
        return
    others = [p for p in params if p not in ("seed", lighting_param)]
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[p] for p in others), []).append(r)
    lines = [f"# {os.path.basename(os.path.normpath(folder))}: fruit detection, one to one, beside chance", "",
             "Mean ± 95 % Student-t interval over the seeds; chance: as many detections per frame, uniform over the image,",
             "from its own stream. Margin: the detector's F1 less chance's, paired by seed (how many seeds it is above",
             "chance). Beats chance: the margin's interval lies above 0. n visible: fruit instances summed over the seeds.", ""]
    for key, group in sorted(groups.items()):
        if others:
            lines += ["**" + ", ".join(f"{parameter(p)[0]} = {v}" for p, v in zip(others, key)) + "**", ""]
        lines += ["| detector | lighting | class | seeds | n visible | P | R | F1 | chance F1 | margin | above chance | beats chance |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for detector in ("leaf_points", "shape", "colour"):
            for lighting in ("front_lit", "backlit"):
                for cls in ("ripe", "unripe"):
                    cell = [r for r in group if number(r.get(f"detection.{detector}.{lighting}.{cls}.visible", "")) is not None]
                    if cell:
                        lines.append(fruit_table_row(cell, detector, lighting, cls))
        lines.append("")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "fruit_detection_table.md"), "w") as f:
        f.write("\n".join(lines))
    print(os.path.join(out_dir, "fruit_detection_table.md"))
