//! `model.png`, the icon an FMI 2.0 FMU carries at its archive root (FMI 2.0.5 §2.3; FMI
//! 3.0 moved it to `terminalsAndIcons/`, and keeping it at the root is harmless): a 64×64
//! picture drawn here pixel by pixel — two spans on piers over a sky, with a wagon on the
//! deck for the train FMU.

/// The PNG bytes of FMU `name`'s icon (`bridge` or `train`).
pub fn png(name: &str) -> Vec<u8> {
    const N: usize = 64;
    let mut rgb = vec![0u8; N * N * 3];
    for y in 0..N {
        for x in 0..N {
            let sky = [150 + (y * 80 / N) as u8, 190 + (y * 50 / N) as u8, 235];
            let deck = (30..35).contains(&y);
            let pier = (35..56).contains(&y) && [20usize, 43].iter().any(|&p| x.abs_diff(p) <= 2);
            let ground = y >= 56;
            let wagon = name == "train" && (18..30).contains(&y) && (12..52).contains(&x);
            let wheel = name == "train"
                && [18usize, 26, 38, 46]
                    .iter()
                    .any(|&w| (x.abs_diff(w) * x.abs_diff(w) + (29usize.abs_diff(y)).pow(2)) <= 6);
            let c = if wheel {
                [40, 40, 40]
            } else if wagon {
                [190, 40, 40]
            } else if deck || pier {
                [110, 110, 120]
            } else if ground {
                [110, 150, 80]
            } else {
                sky
            };
            rgb[(y * N + x) * 3..][..3].copy_from_slice(&c);
        }
    }
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, N as u32, N as u32);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        // Writing to a Vec cannot fail.
        if let Ok(mut w) = enc.write_header() {
            let _ = w.write_image_data(&rgb);
        }
    }
    out
}
