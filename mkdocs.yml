# The documentation site: `python -m mkdocs build --strict` (tests/test_docs.py) or `python -m mkdocs serve`.
site_name: pmpm-codegen
site_description: >-
  A SymPy -> CasADi -> C code generator for the adaptive robust controller of a
  pneumatic-muscle parallel manipulator, with its simulator, firmware, PIL and FMUs.
docs_dir: docs
site_dir: site
strict: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy

markdown_extensions:
  - tables
  - fenced_code
  - toc:
      permalink: true

# Every check as a warning, so that --strict (and `strict: true`) fails on it: a page left out of the nav,
# a nav entry or a link to a file that does not exist under docs/, an absolute link, a link to an anchor
# that the target page does not have.
validation:
  nav:
    omitted_files: warn
    not_found: warn
    absolute_links: warn
  links:
    not_found: warn
    absolute_links: warn
    unrecognized_links: warn
    anchors: warn

nav:
  - Home: index.md
  - User guide:
      - Getting started: user-guide/getting-started.md
      - Commands: user-guide/commands.md
      - The generated code: user-guide/generated-code.md
      - Simulation: user-guide/simulation.md
      - Campaigns: user-guide/campaigns.md
      - Faults: user-guide/faults.md
      - Identification: user-guide/identification.md
      - FMUs: user-guide/fmu.md
      - Firmware: user-guide/firmware.md
      - Processor in the loop: user-guide/pil.md
  - Developer guide:
      - Architecture: developer-guide/architecture.md
      - Design decisions: developer-guide/design-decisions.md
      - Glossary: developer-guide/glossary.md
      - Verification: developer-guide/verification.md
      - Reproducibility: developer-guide/reproducibility.md
      - Mutation testing: developer-guide/mutation-testing.md
      - Benchmarks: developer-guide/benchmarks.md
      - The firmware step's budget: developer-guide/firmware-history.md
  - Reference and results:
      - The model as implemented: model.md
      - Design notes: design-notes.md
      - Results: results.md
      - Identification round trip: identification.md
      - Mutation testing report: mutation.md
