//! When an output is due: at every multiple of its interval (the explicit run's CSV,
//! print and plot schedules, and the instants the Runge-Kutta steps land on).

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Schedule {
    interval: f64,
    /// Index of the next multiple of `interval` that is due.
    next: u64,
}

impl Schedule {
    /// Due first at `first` times the interval (0: at t = 0). An interval that is not
    /// a positive finite number is never due.
    pub fn new(interval: f64, first: u64) -> Self {
        Schedule {
            interval,
            next: first,
        }
    }

    /// The next instant due (infinite when never).
    pub fn next_time(&self) -> f64 {
        if self.interval > 0.0 && self.interval.is_finite() {
            self.next as f64 * self.interval
        } else {
            f64::INFINITY
        }
    }

    /// Due at t, within `tolerance` (a step's round-off)? Moves past t when it is.
    pub fn due(&mut self, t: f64, tolerance: f64) -> bool {
        if self.next_time() > t + tolerance {
            return false;
        }
        // Past every multiple up to t at once: a loop over them would take 1e295
        // turns for an interval of 1e-300 (issue 18).
        let passed = ((t + tolerance) / self.interval).floor();
        let mut next = if passed < u64::MAX as f64 {
            (passed as u64)
                .saturating_add(1)
                .max(self.next.saturating_add(1))
        } else {
            u64::MAX
        };
        // Round-off of the division: the multiple itself decides.
        while next > self.next.saturating_add(1)
            && (next - 1) as f64 * self.interval > t + tolerance
        {
            next -= 1;
        }
        while next < u64::MAX && next as f64 * self.interval <= t + tolerance {
            next += 1;
        }
        self.next = next;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::Schedule;

    #[test]
    fn an_interval_of_1e_300_is_passed_without_a_loop_over_its_multiples() {
        let mut s = Schedule::new(1e-300, 0);
        assert!(s.due(0.0, 0.0));
        assert!(s.due(1e-5, 0.0));
        assert_eq!(s.next, u64::MAX);
        assert!(s.due(2e-5, 0.0));
    }

    #[test]
    fn due_at_each_multiple_once_and_never_without_an_interval() {
        let mut s = Schedule::new(0.1, 0);
        let due: Vec<bool> = [0.0, 0.05, 0.1 - 1e-15, 0.15, 0.2, 0.2]
            .iter()
            .map(|&t| s.due(t, 1e-12))
            .collect();
        assert_eq!(due, [true, false, true, false, true, false]);
        assert!((s.next_time() - 0.3).abs() < 1e-15);
        // Many multiples passed in one step: all at once, the next one after t.
        let mut s = Schedule::new(1e-3, 0);
        assert!(s.due(0.0, 0.0));
        assert!(s.due(0.0105, 1e-12));
        assert!((s.next_time() - 0.011).abs() < 1e-15);
        for interval in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let mut s = Schedule::new(interval, 0);
            assert!(!s.due(1e9, 0.0), "{interval}");
        }
    }
}
