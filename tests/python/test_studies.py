"""The scripted studies of examples/studies/ in their --quick form: files written, and the
physical trends of the paper (resonance near v_res1, suppression near v_res2, seismic
amplification, the constraint band held)."""

import json
import os

import numpy as np
import pytest

from maglev_tools.provenance import read_csv_header
from maglev_tools.runner import Case, FmuInstance, run_cases

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture(scope="module")
def studies(fmu, tmp_path_factory):
    from maglev_tools.paper_studies import run_all

    out = tmp_path_factory.mktemp("studies")
    run_all.main(["--out", str(out), "--quick", "--no-progress", "--fmu", fmu])
    summaries = {}
    for name in ("tables", "tr06", "ziegler_nichols", "speed_sweep", "seismic", "constraints", "section_6_5",
                 "vertical"):
        with open(out / name / "summary.json") as f:
            summaries[name] = json.load(f)
    return out, summaries


def test_every_study_writes_its_files_with_provenance(studies):
    out, summaries = studies
    assert (out / "REPORT.md").exists()
    report = (out / "REPORT.md").read_text()
    for section in ("Tables 1 and 2", "Section 6.1", "Section 6.2", "Section 6.3", "Section 6.4", "Section 6.5",
                    "Vertical ground motion"):
        assert section in report
    for name, summary in summaries.items():
        assert summary["files"], name
        pngs = [f for f in summary["files"] if f.endswith(".png")]
        csvs = [f for f in summary["files"] if f.endswith(".csv")]
        assert pngs and csvs, name
        for f in summary["files"]:
            assert (out / name / f).stat().st_size > 0
        header = read_csv_header(out / name / csvs[0])
        assert header["fmu_guid"] == summary["fmu_guid"]
        assert {"fmpy", "numpy", "python", "project_commit", "fmu_sha256"} <= set(header)


def test_tables_match_the_paper(studies):
    t = studies[1]["tables"]
    assert abs(t["frequencies_Hz"][0] / 2.42 - 1) < 0.005 and t["mode_types"][0] == "antisymmetric"
    assert abs(t["frequencies_Hz"][1] / 2.72 - 1) < 0.005 and t["mode_types"][1] == "symmetric"
    assert abs(t["resonant_speeds_kmh"][0] / 218 - 1) < 0.01
    assert abs(t["resonant_speeds_kmh"][1] / 245 - 1) < 0.01


def test_tr06_is_nearly_quasi_static_and_converged(studies):
    t = studies[1]["tr06"]
    assert 0.95 < t["dynamic amplification (masses / quasi-static)"] < 1.1
    assert t["deflection change dt 0.005 -> 0.001 s (% of peak)"] < 2


def test_ziegler_nichols_finds_the_linearised_boundary(studies):
    t = studies[1]["ziegler_nichols"]
    for name in ("MG-1", "MG-2"):
        c = t["critical"][name]
        assert abs(c["K_cr"] / c["K_cr_linearised"] - 1) < 0.1
        assert abs(c["T_cr"] / c["T_cr_linearised"] - 1) < 0.1
    assert t["fig9_relative_difference_MG1_MG2"] < 0.05


def test_resonance_near_the_first_and_suppression_near_the_second_speed(studies):
    t = studies[1]["speed_sweep"]
    for name in ("MG-1", "MG-2"):
        m = t[name]
        assert m["av_max_at_205"] > 1.4 * m["av_max_at_vres2"]
        assert m["av_max_at_vres1"] > 1.2 * m["av_max_at_vres2"]
        assert 195 <= m["peak_speed_kmh"] <= 225
        # Fig. 11: mid-span is a node of the antisymmetric mode governing v_res1.
        assert m["midspan_v1"] < 0.6 * max(m["profile_v1"])
    assert abs(t["MG-1"]["peak_av_max"] / t["MG-2"]["peak_av_max"] - 1) < 0.2


def test_seismic_inputs_amplify_the_crossing(studies):
    t = studies[1]["seismic"]
    v1 = t["resonant_speeds_kmh"][0]
    for name in ("MG-1", "MG-2"):
        calm, quake, slow = t[name]["no ground motion"], t[name]["seismic c=1000"], t[name]["seismic c=500"]
        assert quake[f"av_max_at_{v1:.1f}"] > 1.5 * calm[f"av_max_at_{v1:.1f}"]
        assert quake["min_av_max"] > 0.05 * 9.81
        assert quake["max_gap"] - quake["min_gap"] > calm["max_gap"] - calm["min_gap"]
        assert quake[f"beam_peak_at_{v1:.1f}"] > calm[f"beam_peak_at_{v1:.1f}"]
        assert slow["peak_av_max"] > quake["peak_av_max"]
    assert abs(t["window_check"][2][-1]) < 0.5  # the default 20 s lead is converged


def test_the_constraint_rule_base_holds_the_band(studies):
    # The paper's rule base (reactive) holds the band at the price of larger control efforts
    # (Fig. 15, conclusion 5); the predictive layer (the default) holds it with a fraction of them.
    t = studies[1]["constraints"]
    for name, h0 in (("MG-1", 0.15), ("MG-2", 0.10)):
        free = t[name]["w/o constraints c=1000"]
        for c in ("c=1000", "c=500"):
            reactive, predictive = t[name][f"reactive {c}"], t[name][f"constraints {c}"]
            for q in (reactive, predictive):
                assert q["min_gap"] >= h0 - 0.02 - 1e-6 and q["max_gap"] <= h0 + 0.02 + 1e-6
                assert q["actuator_dominates_share"] == 1.0 and q["max_constraint_force_p0"] > 0.0
            assert reactive["max_control_effort"] > free["max_control_effort"]
            assert predictive["max_control_effort"] < 0.5 * reactive["max_control_effort"]
        assert free["min_gap"] < h0 - 0.02  # without the rule base the band is left
        for controller in ("reactive", "constraints"):
            efforts = [t[name][f"{controller} {c}"]["max_control_effort"] for c in ("c=500", "c=1000")]
            assert efforts[0] > efforts[1]


def test_section_6_5_sets_the_rule_base_against_the_lp_bound(studies):
    from maglev_tools.paper_studies.section_6_5 import CONFIGS

    out, summaries = studies
    t = summaries["section_6_5"]
    report = (out / "REPORT.md").read_text()
    assert "Section 6.5 against the physical limit" in report
    assert "Judged against the bound with its horizon's lead" in report
    horizon = CONFIGS["predictive"]["control.previewHorizon"]
    for scenario, row in t["scenarios"].items():
        bound, free, reactive = row["lp_bound"], row["no rule base"], row["reactive"]
        assert not free["in_band"] and reactive["in_band"], scenario
        # Any trajectory that keeps the band needs at least the bound: the reactive one too.
        assert 0.0 < bound <= reactive["av_max"], scenario
        assert reactive["ratio_to_bound"] == reactive["av_max"] / bound
        assert reactive["max_constraint_force_p0"] > 0.0 and free["max_constraint_force_p0"] == 0.0
        # The layer's bound: the mass free from its horizon before the entry, so never above the
        # bound at rest until the entry, and still below what the layer itself needs.
        predictive, bound_lead = row["predictive"], row["lp_bound_lead"]
        assert row["bound_lead_s"] == horizon
        assert 0.0 < bound_lead <= bound * (1 + 1e-7), scenario
        assert bound_lead <= predictive["av_max"], scenario
        assert predictive["ratio_to_bound_lead"] == predictive["av_max"] / bound_lead
        # Issue 13's mark for the predictive layer, kept as a guard against regressions: the band
        # held, a_v,max within a_max or three times the bound at rest until the entry. (Against the
        # bound with the lead the TAP017 rows miss it: REPORT.md judges that.)
        assert predictive["in_band"], scenario
        # Under TAP017 the forecast's margins cover the ground: no plan leaves the band ahead (the
        # pulse from the entry outruns them for a few mass-steps, where the backstop holds the band).
        if scenario.startswith("TAP017"):
            assert predictive["preview_fallbacks"] == 0, scenario
        assert predictive["av_max"] <= max(t["a_max_m_s2"], 3.0 * bound), scenario


def test_section_6_5_gives_the_layer_held_and_linear_at_two_steps(studies):
    from maglev_tools.paper_studies.section_6_5 import LAYER_VARIANTS

    out, summaries = studies
    t = summaries["section_6_5"]
    assert t["layer_variants"] == list(LAYER_VARIANTS)
    assert "The predictive layer by input kind" in (out / "REPORT.md").read_text()
    for scenario, row in t["scenarios"].items():
        for label in LAYER_VARIANTS:
            assert row[label]["in_band"], (scenario, label)
        # Held inputs are other data than linear ones: the runs differ (not the same run twice).
        assert row["predictive, held"]["av_max"] != row["predictive"]["av_max"], scenario
    # Issue 26's marks on the demo row: a quarter step moves a_v,max by 1 % at most, for either
    # input kind, and held and linear inputs agree within 3 %.
    demo = t["scenarios"]["TAP017 EW, c = 1000 m/s, 218 km/h"]
    linear, held = demo["predictive"]["av_max"], demo["predictive, held"]["av_max"]
    assert abs(demo["predictive, quarter step"]["av_max"] / linear - 1) <= 0.01
    assert abs(demo["predictive, held, quarter step"]["av_max"] / held - 1) <= 0.01
    assert abs(held / linear - 1) <= 0.03


def test_section_6_5_takes_the_lead_from_the_predictive_layers_horizon():
    from maglev_tools.paper_studies.section_6_5 import preview_horizon

    class Defaults:
        def start(self, name):
            assert name == "control.previewHorizon"
            return 0.7

    assert preview_horizon({"control.previewHorizon": 0.25}, Defaults()) == 0.25
    assert preview_horizon({"control.previewHorizon": 0.0}, Defaults()) == 0.0
    assert preview_horizon({"train.speed": 60.0}, Defaults()) == 0.7


def test_a_reused_instance_equals_fresh_ones_and_a_pool_equals_one_process(fmu):
    cases = [Case({"train.speed": 60.0, "train.entryTime": 0.3, "control.constraints": True}, stop=2.0,
                  histories=("vehicle[2].gap",)),
             Case({"train.speed": 70.0, "train.entryTime": 0.3}, stop=2.0, histories=("vehicle[2].gap",))]
    with FmuInstance(fmu) as one:
        reused = [one.run(c) for c in cases]
    with FmuInstance(fmu) as fresh:
        alone = fresh.run(cases[1])
    assert np.array_equal(reused[1].histories["vehicle[2].gap"], alone.histories["vehicle[2].gap"])
    pooled = run_cases(cases, fmu, jobs=2, progress=False)
    for a, b in zip(pooled, reused):
        assert a.values == b.values


def test_the_runner_feeds_each_vertical_channel(fmu):
    from maglev_tools.records import Record

    t = np.arange(0.0, 3.0001, 0.01)
    rise = Record("slow rise", 0.01, 0.05 * np.where(t < 2.0, 0.5 - 0.5 * np.cos(np.pi * t / 2.0), 1.0),
                  kind="displacement")
    parameters = {"train.entryTime": 10.0, "ground.rightFromLag": False}  # still before the train comes
    midspan = ("bridge.midspanDeflection",)
    with FmuInstance(fmu) as instance:
        still = instance.run(Case(parameters, stop=3.0, histories=midspan))
        left = instance.run(Case(parameters, stop=3.0, vertical=rise, histories=midspan))
        right = instance.run(Case(parameters, stop=3.0, vertical_right=rise, histories=midspan))
        both = instance.run(Case(parameters, stop=3.0, vertical=rise, vertical_right=rise, histories=midspan))
    final = [r.histories["bridge.midspanDeflection"][-1] for r in (still, left, right, both)]
    # Towers raised slowly: the deck follows, rigidly with both, tilted about the other tower with one alone.
    assert final[0] == 0.0 and abs(final[3] - 0.05) < 5e-4, final
    assert abs(final[1] - 0.025) < 5e-4 and abs(final[2] - 0.025) < 5e-4, final


def test_a_discarded_step_is_recorded_not_raised(fmu):
    # P-only with a tiny gain: the loop is unstable and the gap closes (section 6.2).
    case = Case({"train.speed": 245 / 3.6, "train.entryTime": 0.5, "vehicle.nominalGap": 0.10, "control.Kp": 0.02,
                 "control.Ki": 0.0, "control.Kd": 0.0}, stop=12.0)
    with FmuInstance(fmu) as instance:
        result = instance.run(case)
        # The gap closed: a contact, with the mass, its place and the FMU's reason.
        assert result.status == "contact" and 0.5 < result.failed_at < 12.0
        assert result.contact.mass >= 1 and result.contact.gap <= 0 and "touched the guideway" in result.message
        assert result.failed_at < result.contact.time <= result.failed_at + 0.005 + 1e-12
        again = instance.run(Case({"train.speed": 60.0, "train.entryTime": 0.3}, stop=1.0))
        assert again.ok


def test_the_converged_study_reports_the_step_and_the_rail_spread(studies):
    out, _ = studies
    with open(out / "converged" / "summary.json") as f:
        t = json.load(f)
    assert t["internal_step_s"] == 0.0025
    smooth = t["convergence"]["no ground motion"]
    assert abs(smooth["train.maxAcceleration"]["quarter_step_change_percent"]) < 1
    assert abs(smooth["bridge.maxDeckAcceleration"]["quarter_step_change_percent"]) < 1
    assert abs(smooth["bridge.maxDeckAcceleration"]["twice_modes_change_percent"]) < 2
    assert abs(t["sigma_r_mm"]["1-100 m"] - 1.45) < 0.01 and abs(t["sigma_r_mm"]["1-300 m"] - 2.62) < 0.01
    rail = t["rail"]["seismic c=1000"]["train.maxAcceleration"]
    assert rail["min"] <= rail["median"] <= rail["max"] and rail["seeds"] == 2
    assert "Convergence of the headline numbers" in (out / "REPORT.md").read_text()


def test_the_rail_seeds_study_shows_the_spread_next_to_the_smooth_rail(studies):
    out, _ = studies
    with open(out / "rail_seeds" / "summary.json") as f:
        t = json.load(f)
    assert t["files"] == ["rail_seeds.csv"] and (out / "rail_seeds" / "rail_seeds.csv").stat().st_size > 0
    header = read_csv_header(out / "rail_seeds" / "rail_seeds.csv")
    assert header["fmu_guid"] == t["fmu_guid"] and abs(float(header["sigma_r_mm"]) - 1.45) < 0.01
    assert t["rail_band_m"] == [1.0, 100.0] and abs(t["sigma_r_mm"] - 1.45) < 0.01
    assert t["seeds"] == 2 and t["speeds_kmh"] == [218.0] and t["modes"] == 16
    results = t["results"]
    assert set(results) == {"seismic c=1000", "seismic c=500", "reactive rule base", "predictive layer"}
    spread = []
    for config, speeds in results.items():
        for kmh, q in speeds.items():
            for name in t["quantities"]:
                c = q[name]
                assert np.isfinite(c["smooth"]) and np.all(np.isfinite(c["values"])), (config, kmh, name)
                assert c["min"] <= c["median"] <= c["max"] and len(c["values"]) == t["seeds"]
            spread.append(q["train.maxAcceleration"]["max"] > q["train.maxAcceleration"]["min"])
    assert any(spread)  # the seeds differ
    h0, dh = t["nominal_gap_m"], t["gap_band_m"]
    for config in ("reactive rule base", "predictive layer"):
        for kmh, q in results[config].items():
            for seed, (lo, hi) in enumerate(zip(q["train.minGap"]["values"], q["train.maxGap"]["values"]), 1):
                assert lo >= h0 - dh - 1e-6 and hi <= h0 + dh + 1e-6, (config, kmh, seed, lo, hi)
    report = (out / "REPORT.md").read_text()
    assert "on the irregular rail, over seeds" in report and "sigma_r = 1.45 mm" in report


def test_the_vertical_study_shows_each_component_and_its_convergence(studies):
    out, summaries = studies
    t = summaries["vertical"]
    assert t["settings"]["communication_step_s"] == 0.005 and t["settings"]["modes"] == 16
    assert t["settings"]["internal_step_s"] == 0.0025 and t["settings"]["speeds_kmh"] == [218.0]
    rows = {(r["control"], r["ground"]): r for r in t["rows"]}
    assert len(rows) == len(t["rows"]) == 8 and all(r["status"] == "ok" for r in t["rows"])
    calm, vertical = rows[("none", "no ground motion")], rows[("none", "vertical")]
    horizontal, both = rows[("none", "horizontal")], rows[("none", "both")]
    # The vertical component shakes the ride and the deck more than still ground, less than the horizontal one.
    assert calm["av_max"] < vertical["av_max"] < horizontal["av_max"]
    assert calm["deck_en1990"] < vertical["deck_en1990"] < horizontal["deck_en1990"]
    assert vertical["min_gap"] < calm["min_gap"] and vertical["max_gap"] > calm["max_gap"]
    assert both["av_max"] != horizontal["av_max"]  # the two inputs act together
    h0, dh = t["settings"]["nominal_gap_m"], t["settings"]["gap_band_m"]
    for ground in ("horizontal", "both"):
        q = rows[("predictive", ground)]
        assert h0 - dh - 1e-6 <= q["min_gap"] and q["max_gap"] <= h0 + dh + 1e-6, ground
    # Without the rule base the headline rows are converged in the step and the modes.
    for ground in ("horizontal", "vertical", "both"):
        by = t["convergence"][f"none, {ground}"]
        assert set(by) == {"default", "quarter_step", "twice_modes"}
        for refinement in ("quarter_step", "twice_modes"):
            for key in ("av_max", "deck_en1990"):
                assert abs(by[refinement][key] / by["default"][key] - 1) < 0.01, (ground, refinement, key)
    report = (out / "REPORT.md").read_text()
    assert "| 1000 | 218 | none | vertical | " + f"{vertical['av_max']:.4f} |" in report
    assert "![vertical: vertical_av_max.png](vertical/vertical_av_max.png)" in report
