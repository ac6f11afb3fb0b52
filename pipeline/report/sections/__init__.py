"""The report's sections, one module per section, each a pure function from the study
data (``pipeline.report.inputs``) to blocks of the document model."""
