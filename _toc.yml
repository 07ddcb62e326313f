# Table of contents: chapters follow the paper's sections 1-7, then the book's own.
# Not auto-numbered: chapter titles carry the paper's section numbers ("6.1 ..."), and
# paper figures/equations keep the paper's numbers (book/_ext/paper_numbers.py).
format: jb-book
root: book/index
parts:
  - caption: The paper, reproduced
    chapters:
      - file: book/01-introduction
      - file: book/02-translation-dynamics
      - file: book/03-translation-frequencies
      - file: book/04-tilt-dynamics
      - file: book/05-tilt-frequencies
      - file: book/06-results
        sections:
          - file: book/06-1-translating-pivot
          - file: book/06-2-tilting-pivot
      - file: book/07-conclusions
      - file: book/gallery
  - caption: Beyond the paper
    chapters:
      - file: book/nonlinear
      - file: book/mode-shapes
      - file: book/veering
      - file: book/sensitivity
      - file: book/continuum
      - file: book/isolation
      - file: book/parametric
      - file: book/feedback
      - file: book/peers
      - file: book/performance
      - file: book/errata
  - caption: Reference
    chapters:
      - file: book/howto
      - file: book/api
        sections:
          - file: book/api/model
          - file: book/api/modal
          - file: book/api/sweep
          - file: book/api/design
          - file: book/api/veering
          - file: book/api/continuum
          - file: book/api/response
          - file: book/api/response-suspension
          - file: book/api/response-tilt
          - file: book/api/nonlinear
          - file: book/api/parametric
          - file: book/api/feedback
          - file: book/api/published
          - file: book/api/errata
          - file: book/api/claims
          - file: book/api/testing
          - file: book/api/figures
          - file: book/api/figures-translation
          - file: book/api/figures-masses
          - file: book/api/figures-lengths
          - file: book/api/figures-tilt
          - file: book/api/figures-stiffness
          - file: book/api/symbolic
          - file: book/api/symbolic-steps
          - file: book/api/internals
          - file: book/api/kernels
          - file: book/api/figure-internals
          - file: book/api/figure-drawing
      - file: book/cite
      - file: book/bibliography
