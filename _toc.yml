format: jb-book
root: book/index
parts:
  - caption: The exam
    chapters:
      - file: book/ex1_uncertainty
      - file: book/ex2_rp_timing
      - file: book/ex3_control
      - file: book/errata
  - caption: Practice
    chapters:
      - file: book/variants_ex1
      - file: book/variants_ex2
      - file: book/variants_ex3
  - caption: Reference
    chapters:
      - file: book/api
