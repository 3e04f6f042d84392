# Excitation commands for system identification: collective thrust and body rates as sums of
# sines (no randomness, so every awk gives the same file), zero-mean rates so the attitude stays
# within about +-0.6 rad. Usage:
#   awk -v dt=0.02 -v seconds=12 -f assets/examples/make_excitation.awk > excitation.csv
BEGIN {
  if (dt == "") dt = 0.02
  if (seconds == "") seconds = 12
  g = 9.8066
  print "thrust,wx,wy,wz"
  n = int(seconds / dt + 0.5)
  for (k = 0; k < n; k++) {
    t = k * dt
    c = g * (1.06 + 0.25 * sin(2.3 * t) + 0.15 * sin(7.1 * t + 1))
    wx = 2.5 * sin(6.3 * t) + 1.5 * sin(15.7 * t + 0.5)
    wy = 2.5 * sin(5.1 * t + 2) + 1.5 * sin(13.3 * t)
    wz = 1.2 * sin(3.7 * t + 1) + 0.8 * sin(11.9 * t + 2)
    printf "%.6f,%.6f,%.6f,%.6f\n", c, wx, wy, wz
  }
}
