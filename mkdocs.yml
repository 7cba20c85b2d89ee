# The course site: the pages of docs/ as HTML, built offline by scripts/build-site.sh
# (Debian's mkdocs, mkdocs-material, python3-pymdownx and libjs-katex; nothing from another
# host) and served by scripts/serve-site.sh.
site_name: Water rendering in OpenGL
site_description: Real-time water rendering, one technique per chapter
docs_dir: docs
site_dir: build/site
use_directory_urls: true
strict: true

# No nav here: scripts/site/mkdocs_hooks.py makes it from docs/ (the index, the chapters in
# order, the glossary, the costs page, adding a chapter), so a new chapter needs no edit here.
hooks:
  - scripts/site/mkdocs_hooks.py

theme:
  name: material
  font: false          # the system's fonts: no web fonts from another host
  features:
    - navigation.top
  palette:
    primary: indigo
    accent: cyan

markdown_extensions:
  - toc:
      permalink: true
  - tables
  - attr_list
  - md_in_html
  - admonition
  - pymdownx.superfences
  - pymdownx.arithmatex:
      generic: true    # \( \) and \[ \] in elements of class arithmatex, for KaTeX

# Copied into the site by the hooks, from Debian's libjs-katex.
extra_css:
  - assets/katex/katex.min.css
extra_javascript:
  - assets/katex/katex.min.js
  - assets/katex/auto-render.js
  - assets/katex/katex-init.js
