# The coordinator's closer look (REOBSERVE, closer_look.h): how many, and from how far.
budget: 4               # looks per trial
min_distance: 0.5       # m, horizontally from the target to the head camera
max_distance: 0.9       # m; a place (a role short of candidates) is looked over from here
focal_pixels: 433       # the head camera's focal length (fovy 58 degrees, 480 rows)
target_pixels: 150      # a looked-at object's largest extent should span this many pixels
view_pixels: 480        # an object spanning fewer is seen whole: a look that then sees nothing there dismisses it
unmeasured_size: 0.1    # m, for an object whose extents are unknown
stick_elongation: 3.0   # length / width from which an object is looked at from across its length, so both ends show
