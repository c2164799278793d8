//! The plan of a seas request: its sea states, their jobs, and the
//! resumable store of finished sea states.

use super::*;

/// A request made ready for `target`: its sea states (forcing spectra) and
/// the settings shared by all (see [`SeasSpec::plan`]).
#[derive(Debug, Clone)]
pub struct SeasPlan {
    pub(super) spec: SeasSpec,
    pub(super) target: Target,
    pub(super) r: f64,
    pub(super) x_cap: f64,
    pub(super) settings: CellSettings,
    pub(super) jobs: Vec<(CellLabel, ForcingSpectrum)>,
    pub(super) winds: Vec<Option<JobWind>>,
    pub(super) table: Option<ScatterTable>,
    pub(super) grid: Option<(Vec<f64>, Vec<f64>)>,
    pub(super) spectrum: String,
}

/// The resumable store of a request's finished sea states, in order
/// ([`SeasPlan::open_store`]).
#[derive(Debug)]
pub struct SeasStore {
    store: SweepStore<StoredCell>,
    done: usize,
    total: usize,
}

impl SeasStore {
    /// The sea states stored.
    pub fn len(&self) -> usize {
        self.done
    }

    /// Whether no sea state is stored yet.
    pub fn is_empty(&self) -> bool {
        self.done == 0
    }

    /// The sea states of the request.
    pub fn total(&self) -> usize {
        self.total
    }

    /// Appends sea state `cell`, which must be the next one (a store holds
    /// the sea states in order), and flushes it; returns the answer.
    pub fn append(&mut self, cell: usize, answer: CellAnswer) -> Result<CellAnswer> {
        if cell != self.done || cell >= self.total {
            return Err(invalid(
                "store",
                format!(
                    "{}: sea state {cell} is not the next of {} (it holds {})",
                    self.store.path().display(),
                    self.total,
                    self.done
                ),
            ));
        }
        let line = StoredCell { cell, answer };
        self.store.append(&line)?;
        self.done += 1;
        Ok(line.answer)
    }
}

/// One line of the resumable store: a finished sea state.
#[derive(Debug, Serialize, Deserialize)]
struct StoredCell {
    cell: usize,
    answer: CellAnswer,
}

impl SeasPlan {
    /// The number of sea states.
    pub fn len(&self) -> usize {
        self.jobs.len()
    }

    /// Whether there is no sea state (never, for a valid request).
    pub fn is_empty(&self) -> bool {
        self.jobs.is_empty()
    }

    /// The realisations per sea state.
    pub fn realisations(&self) -> usize {
        self.settings.realisations
    }

    /// Whether the request runs brute force (the work [`SeasPlan::records`]
    /// splits).
    pub fn has_brute_force(&self) -> bool {
        self.settings.methods.contains(&SeasMethod::BruteForce)
    }

    fn job(&self, i: usize) -> Result<&(CellLabel, ForcingSpectrum)> {
        self.jobs.get(i).ok_or_else(|| {
            invalid(
                "sea state",
                format!("index {i} is past the {} sea states", self.jobs.len()),
            )
        })
    }

    fn settings_of(&self, i: usize) -> CellSettings {
        let mut s = self.settings.clone();
        s.sample = i == 0;
        if let Some(Some(w)) = self.winds.get(i) {
            s.bounds = w.bounds;
            s.x_s = w.x_s;
        }
        s
    }

    /// The roll equation of sea state `i`: the target's, with the bias of
    /// its mean wind.
    fn target_of(&self, i: usize) -> std::borrow::Cow<'_, Target> {
        match self.winds.get(i) {
            Some(Some(w)) => {
                let mut t = self.target.clone();
                t.model.bias = w.report.bias;
                std::borrow::Cow::Owned(t)
            }
            _ => std::borrow::Cow::Borrowed(&self.target),
        }
    }

    /// The mean wind of sea state `i`, if any.
    pub fn wind(&self, i: usize) -> Option<&CellWind> {
        self.winds.get(i)?.as_ref().map(|w| &w.report)
    }

    fn with_wind(&self, i: usize, mut c: CellAnswer) -> CellAnswer {
        c.wind = self.wind(i).copied();
        c
    }

    /// Every answer for sea state `i` (a sample time history for the first).
    pub fn cell(&self, i: usize, cancel: Option<&AtomicBool>) -> Result<CellAnswer> {
        let (label, forcing) = self.job(i)?;
        let c = seas::cell(
            &self.target_of(i),
            forcing,
            *label,
            &self.settings_of(i),
            cancel,
        )?;
        Ok(self.with_wind(i, c))
    }

    /// The brute-force records of realisations `first .. first + count` of
    /// sea state `i`.
    pub fn records(
        &self,
        i: usize,
        first: u64,
        count: usize,
    ) -> Result<Vec<capsize_roll::seas::monte_carlo::RealisationRecord>> {
        let (_, forcing) = self.job(i)?;
        seas::brute_force_records(
            &self.target_of(i),
            forcing,
            &self.settings_of(i),
            first,
            count,
            None,
        )
    }

    /// [`SeasPlan::cell`] from the records of every part of its brute-force
    /// run (any split): bitwise the same answer.
    pub fn cell_from_records(
        &self,
        i: usize,
        records: Vec<capsize_roll::seas::monte_carlo::RealisationRecord>,
    ) -> Result<CellAnswer> {
        let (label, forcing) = self.job(i)?;
        let c = seas::cell_from_records(
            &self.target_of(i),
            forcing,
            *label,
            &self.settings_of(i),
            records,
        )?;
        Ok(self.with_wind(i, c))
    }

    /// What the store's header holds: the request and the roll equation it
    /// is run on, so that a store of another request is never resumed.
    fn store_config(&self) -> serde_json::Value {
        let mut c = serde_json::json!({
            "kind": "seas",
            "version": env!("CARGO_PKG_VERSION"),
            "spec": self.spec,
            "target": self.target.name,
            "model": self.target.model,
            "omega0_rad_s": self.target.omega0_rad_s,
            "phi_v_rad": self.target.phi_v_rad,
            "r": self.r,
        });
        // Under a mean wind, what the windage made of it (the lever and bias
        // of every sea state), so that a changed [wind] is never resumed.
        if self.spec.wind.is_some()
            && let Some(o) = c.as_object_mut()
        {
            let winds: Vec<Option<&CellWind>> =
                (0..self.jobs.len()).map(|i| self.wind(i)).collect();
            o.insert("winds".into(), serde_json::json!(winds));
        }
        c
    }

    /// Opens (or creates) the resumable store of this plan at `path`, the
    /// file `capsize seas --store` writes: a store of another request or
    /// target is refused. Returns it with the sea states it holds (the
    /// first ones, in order).
    pub fn open_store(&self, path: &Path) -> Result<(SeasStore, Vec<CellAnswer>)> {
        let total = self.jobs.len();
        let (st, done) = SweepStore::<StoredCell>::open(path, &self.store_config())?;
        let mut cells = Vec::with_capacity(total);
        for (k, d) in done.into_iter().enumerate() {
            if d.cell != k || k >= total {
                return Err(invalid(
                    "store",
                    format!("{}: line {} is not sea state {k}", path.display(), k + 2),
                ));
            }
            cells.push(d.answer);
        }
        Ok((
            SeasStore {
                store: st,
                done: cells.len(),
                total,
            },
            cells,
        ))
    }

    /// Runs every sea state in order (keeping them in `store`, and taking
    /// those it already holds, when given).
    pub fn run(
        &self,
        store: Option<&Path>,
        cancel: Option<&AtomicBool>,
        progress: Option<&dyn Fn(usize, usize)>,
    ) -> Result<SeasAnswer> {
        let total = self.jobs.len();
        let (mut store, mut cells) = match store {
            Some(p) => {
                let (st, cells) = self.open_store(p)?;
                (Some(st), cells)
            }
            None => (None, Vec::with_capacity(total)),
        };
        let mut cancelled = false;
        for i in cells.len()..total {
            if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                cancelled = true;
                break;
            }
            let c = self.cell(i, cancel)?;
            if c.brute_force.as_ref().is_some_and(|b| b.cancelled) {
                cancelled = true;
                break;
            }
            let c = match store.as_mut() {
                Some(st) => st.append(i, c)?,
                None => c,
            };
            cells.push(c);
            if let Some(p) = progress {
                p(i + 1, total);
            }
        }
        Ok(self.answer(cells, cancelled))
    }

    /// The answer of the finished sea states `cells` (in order, from the
    /// first), with the scatter table's long-term sums.
    pub fn answer(&self, cells: Vec<CellAnswer>, cancelled: bool) -> SeasAnswer {
        let t = &self.target;
        let table = self.table.as_ref().map(|tb| TableInfo {
            name: tb.name.clone(),
            caveat: tb.caveat.clone(),
            long_term: [
                SeasMethod::BruteForce,
                SeasMethod::SplitTime,
                SeasMethod::Flux,
            ]
            .into_iter()
            .filter_map(|m| LongTerm::of(&cells, m))
            .collect(),
        });
        SeasAnswer {
            target: t.name.clone(),
            omega0_rad_s: t.omega0_rad_s,
            natural_period_s: TAU_S / t.omega0_rad_s,
            phi_v_deg: t.phi_v_rad.map(f64::to_degrees),
            wave_slope_coefficient: self.r,
            capsize_angle_deg: t.deg_of_x(self.x_cap),
            spectrum: self.spectrum.clone(),
            spec: self.spec.clone(),
            cancelled: cancelled || cells.len() < self.jobs.len(),
            cells,
            grid: self.grid.clone(),
            table,
        }
    }
}

const TAU_S: f64 = std::f64::consts::TAU;
