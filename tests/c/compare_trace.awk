# compare_trace.awk: compares two closed-loop traces line by line (`make c-test`).
#   awk -v tol=1e-12 -f tests/c/compare_trace.awk expected.txt actual.txt
# Words must be equal; numbers must agree to tol * max(1, |expected|). Prints the largest
# difference found and exits 1 on any mismatch (or a different number of lines).
function isnum(s) {
    return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/
}
function abs(x) { return x < 0 ? -x : x }
BEGIN { if (tol == "") tol = 1e-12; bad = 0; worst = 0; values = 0 }
FNR == NR { expected[FNR] = $0; n_expected = FNR; next }
{
    n_actual = FNR
    if (!(FNR in expected)) { bad++; next }
    ne = split(expected[FNR], e, " ")
    na = split($0, a, " ")
    if (ne != na) {
        if (bad++ < 5) printf "line %d: %d fields, expected %d\n", FNR, na, ne
        next
    }
    for (i = 1; i <= ne; i++) {
        if (isnum(e[i]) && isnum(a[i])) {
            values++
            d = abs((a[i] + 0) - (e[i] + 0))
            scale = abs(e[i] + 0) > 1 ? abs(e[i] + 0) : 1
            if (d / scale > worst) worst = d / scale
            if (d > tol * scale) {
                if (bad++ < 5) printf "line %d field %d: %s, expected %s\n", FNR, i, a[i], e[i]
            }
        } else if (e[i] != a[i]) {
            if (bad++ < 5) printf "line %d field %d: '%s', expected '%s'\n", FNR, i, a[i], e[i]
        }
    }
}
END {
    if (n_actual != n_expected) {
        printf "%d lines, expected %d\n", n_actual, n_expected
        bad++
    }
    printf "compared %d lines, %d numbers: largest relative difference %.3g (tolerance %g)\n", \
        n_expected, values, worst, tol
    exit bad > 0 ? 1 : 0
}
