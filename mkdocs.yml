# The documentation site: `pip install ".[docs]"`, then `mkdocs build --strict`
# (CI) or `mkdocs serve` (http://127.0.0.1:8000).
site_name: anmpc
site_description: Adaptive nonlinear model predictive control of robot arms, with online estimation and actuator fault detection
repo_name: anmpc
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
markdown_extensions:
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  # docs/changelog.md includes the repository's CHANGELOG.md (one copy).
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [python]
          options:
            show_source: false
            docstring_style: null
            members_order: source
            show_signature_annotations: true
            separate_signature: true
            filters: ["!^_"]
nav:
  - Home: index.md
  - Guide:
      - The paper scenario: paper.md
      - Using it from Python: usage.md
      - Real sensors and sweeps: sweeps.md
      - The momentum chain: momentum.md
      - From C++: cpp.md
      - On a microcontroller: embedded.md
      - Any arm from its URDF: nlink.md
  - Reference:
      - API: api.md
      - Settings: settings.md
      - Choices: choices.md
      - Design: design.md
      - Reliability: reliability.md
      - Performance: performance.md
  - Project:
      - Development: development.md
      - Not yet done: roadmap.md
      - Changelog: changelog.md
