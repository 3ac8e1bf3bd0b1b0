invoc_test_executable(dsl_model_tests
  SOURCES model_loader_test.cc model_search_path_test.cc
  LIBS invoc::dsl)

# Problem files (dsl/problem_loader.h) and docs/dsl.md against the registries.
invoc_test_executable(dsl_problem_tests
  SOURCES problem_loader_test.cc docs_test.cc source_registry_test.cc problem_schema_test.cc
  LIBS invoc::dsl)

# `invoc model BAD.yaml` reports FILE:LINE:COL on stderr and exits 2 (docs/cli.md, "Contracts").
if(TARGET invoc)
  foreach(bad missing-inertia zero-axis moment-arm-row unknown-key nonpositive-mass)
    add_test(NAME dsl.cli_model_bad_${bad}
             COMMAND sh -c "\"$<TARGET_FILE:invoc>\" model \"${INVOC_ROOT}/tests/data/models/${bad}.yaml\" 2>&1 | grep -q '${bad}.yaml:[0-9]*:[0-9]*: '; test $(\"$<TARGET_FILE:invoc>\" model \"${INVOC_ROOT}/tests/data/models/${bad}.yaml\" >/dev/null 2>&1; echo $?) -eq 2")
  endforeach()
  # A TUM Kitchen reach as an identify file's source (dsl/source_registry.h): identified, with
  # weights in result.json (issue 14: every source the schema accepts works in identify).
  add_test(NAME dsl.cli_identify_tum_kitchen
           COMMAND sh -c "out=$(mktemp -d) && \"$<TARGET_FILE:invoc>\" identify \"${INVOC_ROOT}/tests/data/sources/kitchen-reach.yaml\" --out \"$out/r\" --quiet && grep -q '\"weights\"' \"$out/r/result.json\" && grep -q '^  \"status\": \"solved\"' \"$out/r/result.json\"; s=$?; rm -rf \"$out\"; exit $s")
  add_test(NAME dsl.cli_model_fk_planar
           COMMAND sh -c "\"$<TARGET_FILE:invoc>\" model planar-2link --fk 0,0 | grep -qx 'hand 0.65000000000000002 0 0'")
endif()

# User-defined cost terms and constraints as expressions (dsl/node_expression.h, issue 19).
invoc_test_executable(dsl_node_expression_test
  SOURCES node_expression_test.cc guess_and_via_test.cc
  LIBS invoc::dsl invoc::report)
if(TARGET invoc)
  # examples/dsl (issue 19) as a user runs them, each checked by an independent property:
  # table-edge: at every row of trajectory.csv the hand is out of the table, max(x - 0.06,
  # y - 0.50) >= -1 mm (the smooth corner's eps/2), and touches it (>= one row within 1 mm);
  # identify-user-term: the weights of data/planar-reach.csv's truth (0.5, 0.3, 0.2) to 1e-6
  # (a forward solve's exact data on its own grid), the user-defined term under its own name.
  add_test(NAME dsl.example_table_edge
           COMMAND sh -c "out=$(mktemp -d) && \"$<TARGET_FILE:invoc>\" solve \"${INVOC_ROOT}/examples/dsl/table-edge.yaml\" --out \"$out/r\" --quiet && awk -F, 'NR==1{for(i=1;i<=NF;i++){if($i==\"hand_x\")x=i;if($i==\"hand_y\")y=i};next} {a=$x-0.06;b=$y-0.50;m=(a>b?a:b); if(m<-0.001-1e-9)bad++; if(m<0.001)touch++; rows++} END{exit !(rows>0 && bad==0 && touch>0)}' \"$out/r/trajectory.csv\"; s=$?; rm -rf \"$out\"; exit $s")
  add_test(NAME dsl.example_identify_user_term
           COMMAND sh -c "out=$(mktemp -d) && \"$<TARGET_FILE:invoc>\" identify \"${INVOC_ROOT}/examples/dsl/identify-user-term.yaml\" --out \"$out/r\" --quiet && awk '/^  \"weights\": [{]/{on=1;next} on&&/^  [}]/{on=0} on{gsub(/[\",:]/,\"\"); t[$1]=$2} END{d1=t[\"hand_jerk\"]-0.5; d2=t[\"my_joint_jerk\"]-0.3; d3=t[\"torque_change\"]-0.2; exit !(length(t)==3 && d1*d1<1e-12 && d2*d2<1e-12 && d3*d3<1e-12)}' \"$out/r/result.json\"; s=$?; rm -rf \"$out\"; exit $s")
  # via-point: at t = 0.4 s (node 8 of 20) the forward kinematics of the solved joints, by
  # `invoc model --fk` (not the constraint's compiled function), puts the hand at (0.25, 0.45) m
  # within 1e-6 m; then --warm-start from that result stops within 3 Ipopt iterations.
  add_test(NAME dsl.example_via_point
           COMMAND sh -c "out=$(mktemp -d) && inv=\"$<TARGET_FILE:invoc>\" && \"$inv\" solve \"${INVOC_ROOT}/examples/dsl/via-point.yaml\" --out \"$out/r\" --quiet && q=$(awk -F, 'NR==1{for(i=1;i<=NF;i++){if($i==\"t\")t=i;if($i==\"q_shoulder\")a=i;if($i==\"q_elbow\")b=i};next} ($t>0.4-1e-9 && $t<0.4+1e-9){print $a\",\"$b}' \"$out/r/trajectory.csv\") && \"$inv\" model planar-2link --fk \"$q\" | awk '$1==\"hand\"{dx=$2-0.25; dy=$3-0.45; ok=(dx*dx+dy*dy<1e-12)} END{exit !ok}' && \"$inv\" solve \"${INVOC_ROOT}/examples/dsl/via-point.yaml\" --out \"$out/w\" --warm-start \"$out/r\" --quiet && awk '/^  \"iterations\": /{gsub(/,/,\"\"); n=$2; seen=1} END{exit !(seen && n<=3)}' \"$out/w/result.json\"; s=$?; rm -rf \"$out\"; exit $s")
  # final-hand-target: a term at the final time (at: 1) on the hand's squared distance to the
  # hand of (0.9, 1.2), the goal fixing only the elbow: `invoc model --fk` of the last row's
  # joints puts the hand there within 1e-6 m (measured 9e-9 m; 7.8 cm without the term).
  add_test(NAME dsl.example_final_hand_target
           COMMAND sh -c "out=$(mktemp -d) && inv=\"$<TARGET_FILE:invoc>\" && \"$inv\" solve \"${INVOC_ROOT}/examples/dsl/final-hand-target.yaml\" --out \"$out/r\" --quiet && q=$(awk -F, 'NR==1{for(i=1;i<=NF;i++){if($i==\"q_shoulder\")a=i;if($i==\"q_elbow\")b=i};next} {l=$a\",\"$b} END{print l}' \"$out/r/trajectory.csv\") && \"$inv\" model planar-2link --fk \"$q\" | awk '$1==\"hand\"{dx=$2-0.021051414599954438; dy=$3-0.53632252664513702; ok=(dx*dx+dy*dy<1e-12)} END{exit !ok}'; s=$?; rm -rf \"$out\"; exit $s")
  # identify --warm-start from its own result: the lower level starts at the identified motion
  # and the weights are the truth's again (0.5, 0.3, 0.2) to 1e-6.
  add_test(NAME dsl.cli_identify_warm_start
           COMMAND sh -c "out=$(mktemp -d) && \"$<TARGET_FILE:invoc>\" identify \"${INVOC_ROOT}/examples/dsl/identify-user-term.yaml\" --out \"$out/r\" --quiet && \"$<TARGET_FILE:invoc>\" identify \"${INVOC_ROOT}/examples/dsl/identify-user-term.yaml\" --out \"$out/w\" --warm-start \"$out/r\" --quiet && awk '/^  \"weights\": [{]/{on=1;next} on&&/^  [}]/{on=0} on{gsub(/[\",:]/,\"\"); t[$1]=$2} END{d1=t[\"hand_jerk\"]-0.5; d2=t[\"my_joint_jerk\"]-0.3; d3=t[\"torque_change\"]-0.2; exit !(length(t)==3 && d1*d1<1e-12 && d2*d2<1e-12 && d3*d3<1e-12)}' \"$out/w/result.json\"; s=$?; rm -rf \"$out\"; exit $s")
  add_test(NAME dsl.cli_list_symbols
           COMMAND sh -c "\"$<TARGET_FILE:invoc>\" list symbols \"${INVOC_ROOT}/examples/dsl/table-edge.yaml\" | grep -q '^  qdd.elbow  *scalar  *rad/s^2 ' && \"$<TARGET_FILE:invoc>\" list symbols human-arm | grep -q '^  hand.jerk  *vector 3  *m/s^3 '")
endif()
