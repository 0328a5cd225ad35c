"""What the result checks of this folder share (check_results_h5.py under Debian's python3,
check_results_paraview.py under pvpython): the failures gathered, and the membrane's band."""
import sys


class Checks:
    """Collects the failed conditions; report() prints them and exits 1 if any, else 0."""

    def __init__(self, name):
        self.name, self.failures = name, []

    def __call__(self, condition, message):
        if not condition:
            self.failures.append(message)

    def report(self, summary):
        print("%s: %s" % (self.name, summary))
        for f in self.failures:
            print("FAILED: " + f)
        sys.exit(1 if self.failures else 0)


def middle_mean(values, z):
    """The mean of `values` at the heights `z` (numpy arrays) within the middle half of their span:
    the band sigma_radial is measured on (Coupling/Measured height fraction, default 1/2)."""
    middle = abs(z - 0.5 * (z.max() + z.min())) < 0.25 * (z.max() - z.min())
    return values[middle].mean()
