"""Report: results/report/ (report.md, self-contained report.html, LaTeX tables, figures).

The figures and tables a profile yields depend on its studies (pipeline/report/render/figures.py
skips a figure whose study kind is absent), so they are directory outputs. The report()
wrappers, their categories, subcategories and labels and the captions (workflow/report/
*.rst, Jinja-templated per file) serve `snakemake --report`; the subcategory and label
functions are in common.smk. The replay strips are in category "Replays" (replay.smk).
"""


rule report:
    """The report of the profile: report.md, self-contained report.html, LaTeX tables
    and figures, every number read from the Parquet outputs, and records.json, the
    verified result set with its root hash (pipeline.report.build, pipeline.records.chain)."""
    input:
        CHECK,
        runs=expand(layout.STUDY_RUNS, study=list(PROTOCOL.studies)),
        effects=expand(layout.STUDY_EFFECTS, study=list(PROTOCOL.studies)),
        cross_study=expand(layout.FAMILY_EFFECTS, family=PROTOCOL.cross_study_families),
        boundary=expand(layout.STUDY_BOUNDARY, study=PROTOCOL.boundary_studies),
        decisions=expand(layout.STUDY_DECISIONS, study=PROTOCOL.selector_studies),
        calibration=expand(layout.CALIBRATION_TABLE, study=PROTOCOL.calibration_studies,
                           table=calibration.TABLES),
        gate=expand(layout.CALIBRATION_TABLE, study=PROTOCOL.gate_studies,
                    table=gatetable.TABLE),
        perturbation=expand(layout.STUDY_PERTURBATION, study=PROTOCOL.perturbation_studies),
        branch_fidelity=expand(layout.STUDY_BRANCH_FIDELITY,
                               study=PROTOCOL.branch_fidelity_studies),
        replays=REPLAYS,
        identification=identification_records,
        code=CODE["report"],
    output:
        md=report(layout.REPORT, caption="../report/report_md.rst", category="Report",
                  subcategory="Reviewer report", labels={"format": "Markdown"}),
        html=report(layout.REPORT_HTML, caption="../report/report_html.rst",
                    category="Report", subcategory="Reviewer report",
                    labels={"format": "HTML (self-contained)"}),
        tables=report(directory(layout.REPORT_TABLES), patterns=["{name}.tex"],
                      caption="../report/tables.rst", category="Tables",
                      subcategory=report_table_subcategory, labels=report_table_labels),
        records=layout.REPORT_RECORDS,
        # the replay_*.png copies of the strips are left to category "Replays"
        figures=report(directory(layout.REPORT_FIGURES),
                       patterns=["{name,(?!replay_)[^/]+}.png"],
                       caption="../report/figures.rst", category="Figures",
                       subcategory="Paper figure analogues", labels=report_figure_labels),
    params:
        python=PYTHON,
        profile=PROFILE,
        protocol_dir=PROTOCOL_DIR,
        out=lambda wildcards, output: Path(output.md).parent,
    log:
        log_file("report", PROFILE),
    localrule: True
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    shell:
        "{params.python} -m pipeline --protocol-dir {params.protocol_dir}"
        " report --profile {params.profile} --out {params.out}"
        " > {log} 2>&1"
