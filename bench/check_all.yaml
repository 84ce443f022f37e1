# Every kinematically feasible candidate is collision- and road-checked (issue 20's rows
# "check_all"): the work a planner does when it scores the whole set, not only the cheapest.
collision:
  check_all: true
