# Axis plants (type-1 drive, mass with friction, second-order drive), their table,
# and the imperfections wrapper (backlash, encoder, noise).
contourlab_area(cl_plant
  SOURCES
    zoh.cpp
    type1_plant.cpp
    mass_friction_plant.cpp
    second_order_plant.cpp
    plant_table.cpp
    imperfections.cpp
  DEPS cl_util)
