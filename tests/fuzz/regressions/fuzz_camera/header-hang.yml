%YAML:1.0ë†Ècieìts: !!opencä€rÿtmiax
   s: 1
  0 .--:-

nfazge767]
