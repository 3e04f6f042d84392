#!/usr/bin/env bash
# The training experiments of docs/experiments/README.md: trains NAME from
# docs/experiments/configs/NAME.yaml and scores it with `dodgebench run`, writing
# runs/experiments/NAME.pt, NAME.log, NAME-curve.csv and NAME-run/ (runs/ is not committed).
# `run.sh NAME...` runs only those; without a name it runs them all, in the order below.
# A student-NAME is trained from runs/experiments/teacher-NAME.pt (less a -streams... suffix:
# run the teacher first), or from TEACHER=ARCHIVE. Run from anywhere; uses build/bin/dodgebench
# (or $DODGEBENCH). The short runs (3 M steps on the easy level) take 6-12 min each on 2 cores.
#  baseline, low-noise, low-noise-safety: the thesis' CTBR action (the first round of comparisons)
#  velocity-*: the velocity action, one further change each
#  velocity-warm-start-planner-obs*: the imitation alone (--stop-steps 9600)
#  candidates-*: the candidates action (categorical), scored on easy and medium;
#  candidates-*warm-start-planner-obs: the imitation alone (--stop-steps 9600)
#  teacher-candidates-slots: the open-field teacher shipped before teacher-environments (scored
#    on easy, medium and hard)
#  teacher-environments: a teacher trained in the open field and the environments (shipped
#    before teacher-clearance-env; scored on every suite)
#  teacher-48-slots: imitation of the planner seeing 48 obstacles, open field (easy, medium, hard)
#    (stopped by hand after round 4); teacher-48-slots-wide: with a wider slot encoder (stopped
#    after round 2); teacher-48-slots-soft: and soft labels (stopped after round 2);
#  teacher-48-slots-long: the wide encoder, 10 rounds of 10 epochs
#  teacher-clearance: the candidate_clearance observation (48 obstacles) in place of the slots,
#    open field; teacher-clearance-env: the same in the open field and the environments;
#    student-clearance, student-clearance-env: their students (run after their teachers);
#    teacher-clearance-still: teacher-clearance without obstacle velocities (the ablation);
#  teacher-clearance-head: teacher-clearance with the candidate head (one scorer for all
#    candidates); teacher-clearance-head-env: teacher-clearance-env with it;
#    student-clearance-head-env: its student (no obstacle velocities), with the head as well;
#    student-clearance-head-env-streams: the same student, trained without padding and with at
#    most 100 000 steps per iteration (for the 15-minute goal);
#    student-clearance-head-env-streams-envval: that with a validation covering the environments;
#    student-clearance-head-env-streams-estimated: that reading estimated obstacle velocities;
#    teacher-clearance-head-env-still: teacher-clearance-head-env without obstacle velocities;
#    student-clearance-head-env-streams-estimated-envval: that student with the environment
#    validation; student-clearance-head-env-streams-estimated-envval-hard: that with hard levels in
#    its curriculum and validation, and 8 iterations (a student shipped before);
#    student-clearance-head-env-streams-estimated-envval-hard-chunk100: that with 100-step chunks
#    student-clearance-head-env-streams-estimated-envval-hard-warm: that started from the teacher's
#    networks (dagger.skip and dagger.warm_start: teacher)
#    student-clearance-head-env-streams-estimated-envval-hard-skip: that without the warm start
#    student-clearance-head-env-streams-estimated-envval-hard-warm-still: the warm start with
#    obstacle_velocities: false (the motion only through the memory)
#  teacher-lookahead: the fast teacher, imitation of builtin:lookahead (open field, scored on
#    easy, medium and hard); student-lookahead: its student; teacher-lookahead-loop: the same
#    from builtin:lookahead:speed=17 with its path model of the attitude and the motors;
#    student-lookahead-loop: its student; teacher-lookahead-loop-12: that teacher with 12 rounds
#    of imitation in place of 8; student-lookahead-loop-12: its student; teacher-lookahead-env:
#    that recipe in the open field and the environments, from builtin:lookahead:speed=17,slow=2.5
#    (scored on every suite; the shipped teacher, assets/policies/teacher.pt, whose log and curve
#    are results/training/teacher.log and teacher-curve.csv); student-lookahead-env: its student;
#    student-lookahead-env-streams-lr4: that student at a tenth of the learning rate (the shipped
#    student, assets/policies/student.pt);
#    student-lookahead-env-streams-untrained: that student before training (open-field hard and
#    street-hard only); teacher-lookahead-env-still: the shipped teacher's configuration without
#    obstacle velocities (the Table 5.1 ablation)
set -euo pipefail
# The body is one block, read whole before it runs: editing this file during a run is safe.
{
cd "$(dirname "${BASH_SOURCE[0]}")/../../.."
bin=${DODGEBENCH:-build/bin/dodgebench}
configs=docs/experiments/configs
out=runs/experiments
mkdir -p "$out"
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  names=(baseline low-noise low-noise-safety velocity-action velocity-24-slots velocity-course
         velocity-world-frame velocity-thesis-reward velocity-warm-start
         velocity-warm-start-planner-obs velocity-warm-start-planner-obs-512
         candidates-warm-start-planner-obs candidates-warm-start-planner-obs-ppo
         candidates-slots-warm-start-planner-obs teacher-candidates-slots teacher-environments
         teacher-48-slots teacher-48-slots-wide teacher-48-slots-soft teacher-48-slots-long
         teacher-clearance teacher-clearance-env student-clearance student-clearance-env
         teacher-clearance-still teacher-clearance-head teacher-clearance-head-env
         student-clearance-head-env student-clearance-head-env-streams
         student-clearance-head-env-streams-envval student-clearance-head-env-streams-estimated
         teacher-clearance-head-env-still student-clearance-head-env-streams-estimated-envval
         student-clearance-head-env-streams-estimated-envval-hard
         student-clearance-head-env-streams-estimated-envval-hard-chunk100
         student-clearance-head-env-streams-estimated-envval-hard-warm
         student-clearance-head-env-streams-estimated-envval-hard-skip
         student-clearance-head-env-streams-estimated-envval-hard-warm-still teacher-lookahead
         student-lookahead teacher-lookahead-loop student-lookahead-loop teacher-lookahead-loop-12
         student-lookahead-loop-12 teacher-lookahead-env student-lookahead-env
         student-lookahead-env-streams-lr4 student-lookahead-env-streams-untrained
         teacher-lookahead-env-still)
fi
for name in "${names[@]}"; do
  extra=()
  suites=(--suite dodgedrone-easy)
  case "$name" in
    velocity-warm-start-planner-obs*|candidates-*warm-start-planner-obs) extra=(--stop-steps 9600) ;;
  esac
  case "$name" in
    candidates-*) suites+=(--suite dodgedrone-medium) ;;
    teacher-candidates-*|teacher-48-slots*|teacher-clearance|teacher-clearance-still|teacher-clearance-head|student-clearance|teacher-lookahead-loop*|student-lookahead-loop*|teacher-lookahead|student-lookahead) suites+=(--suite dodgedrone-medium --suite dodgedrone-hard) ;;
    teacher-environments|*-lookahead-env|*-lookahead-env-streams*|*-lookahead-env-still|teacher-clearance-env|student-clearance-env|*-head-env|*-head-env-streams*|*-head-env-still)
      suites+=(--suite dodgedrone-medium --suite dodgedrone-hard)
      for e in warehouse street forest wasteland; do
        for l in easy medium hard; do suites+=(--suite "$e-$l"); done
      done ;;
  esac
  case "$name" in
    *-untrained) suites=(--suite dodgedrone-hard --suite street-hard) ;;
  esac
  [ -f "$configs/$name.yaml" ] || { echo "run.sh: no $configs/$name.yaml" >&2; exit 2; }
  case "$name" in
    student-*)  # the student of the teacher of the same name (less a -streams... suffix)
      teacher=${name#student-}
      teacher=${TEACHER:-$out/teacher-${teacher%%-streams*}.pt}
      [ -f "$teacher" ] || { echo "run.sh: $name needs its teacher $teacher (train it first, or set TEACHER=ARCHIVE)" >&2; exit 2; }
      "$bin" train student --config "$configs/$name.yaml" --teacher "$teacher" \
          --out "$out/$name.pt" --curve "$out/$name-curve.csv" 2> "$out/$name.log" ;;
    *)
      "$bin" train teacher --config "$configs/$name.yaml" --out "$out/$name.pt" \
          --curve "$out/$name-curve.csv" "${extra[@]}" 2> "$out/$name.log" ;;
  esac
  rm -rf "$out/$name-run"  # a rerun replaces the run before
  "$bin" run --policy "$out/$name.pt" "${suites[@]}" --quiet --out "$out/$name-run" > /dev/null
  grep -v '^#' "$out/$name-run/summary.csv" | cut -d, -f1-9 | tail -n +2
done
exit
}
