"""The studies of docs/study.md, docs/wavelength.md, docs/stability.md and docs/accuracy.md."""
