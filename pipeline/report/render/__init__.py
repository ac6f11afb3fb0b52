"""Renderers of the report's document model (``document``): Markdown, self-contained
HTML, LaTeX tables, and the figures (``figures``, drawing what ``figure_data`` selects)."""
