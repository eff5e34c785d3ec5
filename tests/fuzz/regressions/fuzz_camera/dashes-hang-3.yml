%YAML:1.0ft02.jpg
  - lefteft0 .jp6tf0.g
jpg
  - left07.jpg
  - left08.jpg
  - lejpg
  -g
  - left11.ÿÿÿÿÿÿÿleft12.jpg
  eft13.jpg
  --->ft14.jpg
