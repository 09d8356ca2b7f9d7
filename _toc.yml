format: jb-book
root: book/index
chapters:
  - file: book/ex1_uncertainty
  - file: book/ex2_rp_timing
  - file: book/ex3_control
  - file: book/errata
  - file: book/api
