contourlab_area(cl_sim
  SOURCES scenario.cpp simulation.cpp axis_runtime.cpp disturbance.cpp validate.cpp
          reference_stage.cpp control_step.cpp run_metrics.cpp trace_recorder.cpp batch_estimators.cpp
          run_budget.cpp
  DEPS cl_analysis cl_motion cl_plant cl_control cl_estimate cl_gcode cl_cutting cl_geometry cl_util)
