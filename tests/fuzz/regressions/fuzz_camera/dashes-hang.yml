%YAML:1.0
---cols_he: 2
cam-era_matrix: !!p
 ÿÿÿÿÿÿ  rows:3
   data: ]
