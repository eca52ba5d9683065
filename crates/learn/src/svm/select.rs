//! The inner loops of the SMO ([`super::smo`]) over its packed working set: the two scans
//! of the working-pair selection (Fan, Chen & Lin 2005, WSS 2, as libsvm's
//! `select_working_set`) and the gradient update, fused with the next first scan.
//!
//! Each has a portable form and, on x86-64 CPUs with AVX2 (detected at run time), a
//! four-lane form. Both give the same bits: the scans are exact comparisons with the same
//! tie rule (the last maximiser in index order: per lane the last, across lanes the largest
//! index among equal values), and the arithmetic is the same plain adds, multiplies and
//! divides in the same order (no fused multiply-add). The tests compare the two on inputs
//! full of ties, and `smo`'s tests compare the solver with the plain loop of
//! `smo_reference` bit for bit.
//!
//! Set membership (I_up, I_low) is a mask per variable: [`IN`] or 0.

use super::smo::TAU;

/// Mask of a member of I_up or I_low (all bits set; 0 otherwise).
pub(super) const IN: u64 = u64::MAX;

/// The mask of a membership flag.
pub(super) fn mask(member: bool) -> u64 {
    if member { IN } else { 0 }
}

/// Whether the four-lane forms can run on this CPU.
pub(super) fn avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::arch::is_x86_feature_detected!("avx2");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

// The scans take `AVX` as a constant: `true` selects the four-lane form, which the solver
// compiled for AVX2 inlines (no call and no feature check per iteration); `false` the
// portable one. They are `unsafe` for that reason alone.

/// The first index of the working pair: the last position p of I_up (`up`) maximising
/// −G_p, with that maximum m(α); `None` if I_up is empty.
///
/// # Safety
/// `AVX` only where [`avx2`] holds.
#[inline(always)]
pub(super) unsafe fn first_index<const AVX: bool>(yg: &[f64], up: &[u64]) -> Option<(usize, f64)> {
    #[cfg(target_arch = "x86_64")]
    if AVX {
        // SAFETY: the CPU supports AVX2 (the caller's contract).
        return unsafe { x86::first_index(yg, up) };
    }
    first_index_portable(yg, up)
}

/// The second index: among the positions t of I_low (`low`) with b_t = gmax + G_t > 0, the
/// last maximiser of the objective decrease b_t²/q_t, q_t = K_ii + K_tt − 2K_it (K_ii =
/// `kii`, K_tt = `diag`, K_it = `ki`; q ≤ 0 replaced by TAU); with M(α), the maximum of G
/// over I_low (−∞ if empty). `score_buf` is scratch space (its content is overwritten).
///
/// # Safety
/// `AVX` only where [`avx2`] holds.
#[inline(always)]
pub(super) unsafe fn second_index<const AVX: bool>(
    yg: &[f64],
    low: &[u64],
    diag: &[f64],
    ki: &[f64],
    kii: f64,
    gmax: f64,
    score_buf: &mut Vec<f64>,
) -> (Option<usize>, f64) {
    #[cfg(target_arch = "x86_64")]
    if AVX {
        // SAFETY: the CPU supports AVX2 (the caller's contract).
        return unsafe { x86::second_index(yg, low, diag, ki, kii, gmax, score_buf) };
    }
    let _ = score_buf;
    second_index_portable(yg, low, diag, ki, kii, gmax)
}

/// G_t += K_it·di + K_jt·dj for every t, then [`first_index`] on the new G (one pass).
///
/// # Safety
/// `AVX` only where [`avx2`] holds.
#[inline(always)]
pub(super) unsafe fn update_then_first_index<const AVX: bool>(
    yg: &mut [f64],
    up: &[u64],
    ki: &[f64],
    kj: &[f64],
    di: f64,
    dj: f64,
) -> Option<(usize, f64)> {
    #[cfg(target_arch = "x86_64")]
    if AVX {
        // SAFETY: the CPU supports AVX2 (the caller's contract).
        return unsafe { x86::update_then_first_index(yg, up, ki, kj, di, dj) };
    }
    update_gradient_portable(yg, ki, kj, di, dj);
    first_index_portable(yg, up)
}

#[inline(always)]
fn update_gradient_portable(yg: &mut [f64], ki: &[f64], kj: &[f64], di: f64, dj: f64) {
    let a = yg.len();
    for ((g, x), z) in yg.iter_mut().zip(&ki[..a]).zip(&kj[..a]) {
        *g += x * di + z * dj;
    }
}

/// The portable scan of [`first_index`].
fn first_index_portable(yg: &[f64], up: &[u64]) -> Option<(usize, f64)> {
    let mut best: Option<(usize, f64)> = None;
    for (p, (&g, &m)) in yg.iter().zip(up).enumerate() {
        let v = -g;
        if m != 0 && best.is_none_or(|(_, b)| v >= b) {
            best = Some((p, v));
        }
    }
    best
}

/// The portable scan of [`second_index`].
fn second_index_portable(
    yg: &[f64],
    low: &[u64],
    diag: &[f64],
    ki: &[f64],
    kii: f64,
    gmax: f64,
) -> (Option<usize>, f64) {
    let (mut j, mut best, mut gmax2) = (None, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in 0..yg.len() {
        if low[p] == 0 {
            continue;
        }
        let v = yg[p];
        gmax2 = gmax2.max(v);
        let b = gmax + v;
        if b > 0.0 {
            let s = score(b, kii, diag[p], ki[p]);
            if s >= best {
                best = s;
                j = Some(p);
            }
        }
    }
    (j, gmax2)
}

/// The objective decrease b²/q of a candidate (libsvm's −obj_diff).
#[inline(always)]
fn score(b: f64, kii: f64, ktt: f64, kit: f64) -> f64 {
    let mut q = kii + ktt - 2.0 * kit;
    if q <= 0.0 {
        q = TAU;
    }
    b * b / q
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    //! Four lanes per 256-bit register. A scan keeps only the running maximum per lane (the
    //! arrays' last partial chunk is read again as the overlapping chunk ending at the last
    //! element: a maximum over a set does not mind repeats); the position of the maximum is
    //! then found by a second, backward scan for the last member equal to it, which stops
    //! at the first hit. Tracking the position in every chunk of the forward scan costs more
    //! than this short backward scan.

    use super::*;
    use std::arch::x86_64::*;

    /// Offsets of the chunks covering 0..a (a ≥ 4): every multiple of 4 below a − 3, then
    /// a − 4 if a is not a multiple of 4.
    #[inline(always)]
    fn chunk_offsets(a: usize) -> impl Iterator<Item = usize> {
        let full = a / 4;
        (0..full)
            .map(|c| 4 * c)
            .chain((4 * full < a).then_some(a - 4))
    }

    /// Offsets of the chunks covering 0..a backwards (a ≥ 4): a − 4, a − 8, … while ≥ 0,
    /// then 0 if a is not a multiple of 4.
    #[inline(always)]
    fn chunk_offsets_rev(a: usize) -> impl Iterator<Item = usize> {
        let full = a / 4;
        (1..=full)
            .map(move |c| a - 4 * c)
            .chain((4 * full < a).then_some(0))
    }

    #[inline(always)]
    unsafe fn load_mask(m: &[u64], o: usize) -> __m256d {
        // SAFETY: the caller guarantees o + 4 ≤ m.len().
        unsafe { _mm256_castsi256_pd(_mm256_loadu_si256(m.as_ptr().add(o) as *const __m256i)) }
    }

    /// The maximum of the four lanes.
    #[inline(always)]
    unsafe fn hmax(v: __m256d) -> f64 {
        // SAFETY: AVX2 is enabled in every caller.
        unsafe {
            let w = _mm256_max_pd(v, _mm256_permute2f128_pd::<1>(v, v));
            let w = _mm256_max_pd(w, _mm256_permute_pd::<0b0101>(w));
            _mm256_cvtsd_f64(w)
        }
    }

    /// −G on I_up, −∞ elsewhere, the chunk at o.
    #[inline(always)]
    unsafe fn neg_up(yg: &[f64], up: &[u64], o: usize) -> __m256d {
        // SAFETY: the caller guarantees o + 4 ≤ the slices' lengths.
        unsafe {
            let v = _mm256_xor_pd(_mm256_loadu_pd(yg.as_ptr().add(o)), _mm256_set1_pd(-0.0));
            _mm256_blendv_pd(_mm256_set1_pd(f64::NEG_INFINITY), v, load_mask(up, o))
        }
    }

    /// The last position p with `hit(p's chunk)` set for lane p (a ≥ 4), scanning backwards.
    #[inline(always)]
    unsafe fn last_hit(a: usize, hit: impl Fn(usize) -> i32) -> Option<usize> {
        for o in chunk_offsets_rev(a) {
            let m = hit(o);
            if m != 0 {
                return Some(o + 31 - (m as u32).leading_zeros() as usize);
            }
        }
        None
    }

    /// The last member of I_up maximising −G, with that maximum (a ≥ 4), given the maximum.
    #[inline(always)]
    unsafe fn first_from_max(yg: &[f64], up: &[u64], best: f64) -> Option<(usize, f64)> {
        if best == f64::NEG_INFINITY {
            // No member (a member's −G is finite).
            return None;
        }
        // SAFETY: every load reads 4 elements at o, o + 4 ≤ a ≤ the slices' lengths.
        unsafe {
            let bv = _mm256_set1_pd(best);
            last_hit(yg.len(), |o| {
                let eq = _mm256_cmp_pd::<_CMP_EQ_OQ>(neg_up(yg, up, o), bv);
                _mm256_movemask_pd(eq)
            })
        }
        .map(|p| (p, -yg[p]))
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    pub(super) unsafe fn first_index(yg: &[f64], up: &[u64]) -> Option<(usize, f64)> {
        let a = yg.len();
        if a < 4 {
            return first_index_portable(yg, up);
        }
        assert!(up.len() >= a);
        // SAFETY: every load reads 4 elements at o, o + 4 ≤ a ≤ the slices' lengths.
        unsafe {
            let mut m = _mm256_set1_pd(f64::NEG_INFINITY);
            for o in chunk_offsets(a) {
                m = _mm256_max_pd(m, neg_up(yg, up, o));
            }
            first_from_max(yg, up, hmax(m))
        }
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    pub(super) unsafe fn second_index(
        yg: &[f64],
        low: &[u64],
        diag: &[f64],
        ki: &[f64],
        kii: f64,
        gmax: f64,
        score_buf: &mut Vec<f64>,
    ) -> (Option<usize>, f64) {
        let a = yg.len();
        if a < 4 {
            return second_index_portable(yg, low, diag, ki, kii, gmax);
        }
        assert!(low.len() >= a && diag.len() >= a && ki.len() >= a);
        score_buf.resize(a, 0.0);
        let sc = score_buf.as_mut_ptr();
        // SAFETY: every load and store touches 4 elements at o, o + 4 ≤ a ≤ the slices'
        // lengths (score_buf has a elements).
        unsafe {
            let neg_inf = _mm256_set1_pd(f64::NEG_INFINITY);
            let zero = _mm256_setzero_pd();
            let two = _mm256_set1_pd(2.0);
            let tau = _mm256_set1_pd(TAU);
            let kiiv = _mm256_set1_pd(kii);
            let gmaxv = _mm256_set1_pd(gmax);
            let mut gmax2 = neg_inf;
            let mut best = neg_inf;
            for o in chunk_offsets(a) {
                let v = _mm256_loadu_pd(yg.as_ptr().add(o));
                let m = load_mask(low, o);
                gmax2 = _mm256_max_pd(gmax2, _mm256_blendv_pd(neg_inf, v, m));
                let b = _mm256_add_pd(gmaxv, v);
                let valid = _mm256_and_pd(m, _mm256_cmp_pd::<_CMP_GT_OQ>(b, zero));
                let kit = _mm256_loadu_pd(ki.as_ptr().add(o));
                let ktt = _mm256_loadu_pd(diag.as_ptr().add(o));
                let q = _mm256_sub_pd(_mm256_add_pd(kiiv, ktt), _mm256_mul_pd(two, kit));
                let q = _mm256_blendv_pd(q, tau, _mm256_cmp_pd::<_CMP_LE_OQ>(q, zero));
                let s = _mm256_div_pd(_mm256_mul_pd(b, b), q);
                // A candidate's score is ≥ 0, so −∞ marks a non-candidate.
                let s = _mm256_blendv_pd(neg_inf, s, valid);
                _mm256_storeu_pd(sc.add(o), s);
                best = _mm256_max_pd(best, s);
            }
            let best = hmax(best);
            let j = if best == f64::NEG_INFINITY {
                None
            } else {
                let bv = _mm256_set1_pd(best);
                last_hit(a, |o| {
                    _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_EQ_OQ>(_mm256_loadu_pd(sc.add(o)), bv))
                })
            };
            let mut g2 = [0.0; 4];
            _mm256_storeu_pd(g2.as_mut_ptr(), gmax2);
            (j, g2.iter().fold(f64::NEG_INFINITY, |m, &v| m.max(v)))
        }
    }

    #[target_feature(enable = "avx2")]
    #[inline]
    pub(super) unsafe fn update_then_first_index(
        yg: &mut [f64],
        up: &[u64],
        ki: &[f64],
        kj: &[f64],
        di: f64,
        dj: f64,
    ) -> Option<(usize, f64)> {
        let a = yg.len();
        if a < 4 {
            update_gradient_portable(yg, ki, kj, di, dj);
            return first_index_portable(yg, up);
        }
        assert!(up.len() >= a && ki.len() >= a && kj.len() >= a);
        let full = 4 * (a / 4);
        // SAFETY: every load and store touches 4 elements at o, o + 4 ≤ a ≤ the slices'
        // lengths.
        unsafe {
            let (div, djv) = (_mm256_set1_pd(di), _mm256_set1_pd(dj));
            let sign = _mm256_set1_pd(-0.0);
            let neg_inf = _mm256_set1_pd(f64::NEG_INFINITY);
            let mut m = neg_inf;
            for o in (0..full).step_by(4) {
                let x = _mm256_loadu_pd(ki.as_ptr().add(o));
                let z = _mm256_loadu_pd(kj.as_ptr().add(o));
                let step = _mm256_add_pd(_mm256_mul_pd(x, div), _mm256_mul_pd(z, djv));
                let g = _mm256_add_pd(_mm256_loadu_pd(yg.as_ptr().add(o)), step);
                _mm256_storeu_pd(yg.as_mut_ptr().add(o), g);
                let v = _mm256_blendv_pd(neg_inf, _mm256_xor_pd(g, sign), load_mask(up, o));
                m = _mm256_max_pd(m, v);
            }
            if full < a {
                update_gradient_portable(&mut yg[full..], &ki[full..], &kj[full..], di, dj);
                m = _mm256_max_pd(m, neg_up(yg, up, a - 4));
            }
            first_from_max(yg, up, hmax(m))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// G, I_up, I_low, K_tt and a kernel row of one test case.
    struct Case {
        yg: Vec<f64>,
        up: Vec<u64>,
        low: Vec<u64>,
        diag: Vec<f64>,
        ki: Vec<f64>,
    }

    /// Inputs with many exact ties (values from a small set) and every length 0…40.
    fn cases() -> Vec<Case> {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let mut out = Vec::new();
        for a in 0..41 {
            for _ in 0..20 {
                let pick = |r: &mut ChaCha8Rng, s: &[f64]| s[r.random_range(0..s.len())];
                out.push(Case {
                    yg: (0..a)
                        .map(|_| pick(&mut rng, &[-1.0, -0.5, 0.0, 0.25, 1.0]))
                        .collect(),
                    up: (0..a).map(|_| mask(rng.random_bool(0.6))).collect(),
                    low: (0..a).map(|_| mask(rng.random_bool(0.6))).collect(),
                    diag: vec![1.0; a],
                    ki: (0..a)
                        .map(|_| pick(&mut rng, &[0.2, 0.5, 1.0, 0.5]))
                        .collect(),
                });
            }
        }
        out
    }

    /// The dispatched scans (AVX2 where the CPU has it) equal the portable ones exactly:
    /// same position, same bits of the maxima.
    #[test]
    fn scans_equal_portable_form_with_ties() {
        for Case {
            yg,
            up,
            low,
            diag,
            ki,
        } in cases()
        {
            // SAFETY: the four-lane forms only where the CPU has AVX2.
            let fast_first = unsafe {
                if avx2() {
                    first_index::<true>(&yg, &up)
                } else {
                    first_index::<false>(&yg, &up)
                }
            };
            assert_eq!(fast_first, first_index_portable(&yg, &up));
            let a = yg.len();
            let kii = 1.0;
            for gmax in [-0.5, 0.0, 0.5, 1.0] {
                let mut buf = Vec::new();
                // SAFETY: the four-lane form only where the CPU has AVX2.
                let fast = unsafe {
                    if avx2() {
                        second_index::<true>(&yg, &low, &diag, &ki, kii, gmax, &mut buf)
                    } else {
                        second_index::<false>(&yg, &low, &diag, &ki, kii, gmax, &mut buf)
                    }
                };
                let plain = second_index_portable(&yg, &low, &diag, &ki, kii, gmax);
                assert_eq!(fast.0, plain.0, "a={a} gmax={gmax}");
                assert_eq!(fast.1.to_bits(), plain.1.to_bits());
            }
        }
    }

    /// The fused update and scan equal the plain update followed by the plain scan.
    #[test]
    fn fused_update_equals_portable_form() {
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        for Case { yg, up, ki, .. } in cases() {
            let kj: Vec<f64> = ki.iter().rev().map(|k| k * 0.7).collect();
            let (di, dj) = (rng.random::<f64>() - 0.5, rng.random::<f64>() - 0.5);
            let (mut fast, mut plain) = (yg.clone(), yg);
            // SAFETY: the four-lane form only where the CPU has AVX2.
            let f = unsafe {
                if avx2() {
                    update_then_first_index::<true>(&mut fast, &up, &ki, &kj, di, dj)
                } else {
                    update_then_first_index::<false>(&mut fast, &up, &ki, &kj, di, dj)
                }
            };
            update_gradient_portable(&mut plain, &ki, &kj, di, dj);
            assert!(
                fast.iter()
                    .zip(&plain)
                    .all(|(x, y)| x.to_bits() == y.to_bits())
            );
            assert_eq!(f, first_index_portable(&plain, &up));
        }
    }
}
