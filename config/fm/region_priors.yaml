# Where things usually are: how likely an object of a category is found in a
# region of each kind. The offline backend ranks the inspectable regions by
# the summed likelihood of the task's role categories (pi_R).
default: 0.05
categories:
  cup:          {cabinet: 0.70, drawer: 0.05, bin: 0.05, surface: 0.20}
  mug:          {cabinet: 0.70, drawer: 0.05, bin: 0.05, surface: 0.20}
  bowl:         {cabinet: 0.70, drawer: 0.05, bin: 0.05, surface: 0.20}
  plate:        {cabinet: 0.70, drawer: 0.05, bin: 0.05, surface: 0.20}
  spoon:        {drawer: 0.80, cabinet: 0.05, bin: 0.05, surface: 0.10}
  stirrer:      {drawer: 0.70, cabinet: 0.10, bin: 0.05, surface: 0.15}
  coffee jar:   {cabinet: 0.60, drawer: 0.05, surface: 0.35}
  pitcher:      {cabinet: 0.40, surface: 0.60}
  pot:          {cabinet: 0.50, surface: 0.50}
  screwdriver:  {drawer: 0.45, cabinet: 0.45, surface: 0.10}
  power driver: {cabinet: 0.70, drawer: 0.10, surface: 0.20}
  screw:        {drawer: 0.75, cabinet: 0.15, bin: 0.05, surface: 0.05}
  remote:       {surface: 0.80, drawer: 0.20}
