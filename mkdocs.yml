# The documentation site: `make docs` generates the reference pages (benchmarks/docs_pages.py), then
# builds with `mkdocs build --strict`, where a broken link or anchor fails the build.
site_name: robot-zoo
site_description: Stable-Baselines3 suite for robot-control tasks, with tuned configs and trained policies
repo_url: https://github.com/robot-zoo/robot-zoo
edit_uri: ""
docs_dir: docs
site_dir: site
strict: true

theme:
  name: material
  features: [navigation.sections, navigation.top, content.code.copy, search.highlight]
  palette:
    - scheme: default
      toggle: {icon: material/brightness-7, name: dark mode}
    - scheme: slate
      toggle: {icon: material/brightness-4, name: light mode}

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
  not_found: warn

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc: {permalink: true}
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.snippets: {base_path: ["."], check_paths: true}

plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: ["."]
          options: {show_source: false, docstring_style: sphinx, members_order: source, show_root_heading: true,
                    show_signature_annotations: true, separate_signature: true}

nav:
  - Home: index.md
  - Getting started:
      - Two commands: getting-started.md
      - Installation: install.md
      - Everyday use: usage.md
  - Using the suite:
      - Tasks: tasks.md
      - Training and configs: training.md
      - Domain randomisation: randomisation.md
      - Trained policies: policies.md
      - Seeing a policy: seeing.md
      - Searches (Optuna): searches.md
      - Campaigns (Ray): campaigns.md
      - Learning from demonstrations: demonstrations.md
      - Deploying (ONNX): deploying.md
      - Run folders and safety: run-folders.md
      - The course notes: course.md
  - Reference:
      - CLI: reference/cli.md
      - Python API: api.md
      - Architecture: architecture.md
  - Results: results.md
  - Benchmarks:
      - The flagship study: benchmarks/flagship.md
      - Against RL Zoo and plain SB3: benchmarks/versus.md
      - Throughput: benchmarks/throughput.md
      - The test suite: benchmarks/test-suite.md
      - Fault injection: benchmarks/faults.md
  - Changelog: changelog.md
  - License: license.md
