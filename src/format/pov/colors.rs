//! The common colour names of POV-Ray 3.7's standard `colors.inc`, built in: after
//! `#include "colors.inc"` (no file is read) these names are defined as colours
//! `<red, green, blue, filter, transmit>`. Values are POV-Ray's (checked against the
//! colors.inc shipped with POV-Ray 3.7); the grey ramp `Gray05` … `Gray95` is White × n/100.

/// (name, r, g, b, filter). All transmit values are 0.
const TABLE: &[(&str, f64, f64, f64, f64)] = &[
    ("Red", 1.0, 0.0, 0.0, 0.0),
    ("Green", 0.0, 1.0, 0.0, 0.0),
    ("Blue", 0.0, 0.0, 1.0, 0.0),
    ("Yellow", 1.0, 1.0, 0.0, 0.0),
    ("Cyan", 0.0, 1.0, 1.0, 0.0),
    ("Magenta", 1.0, 0.0, 1.0, 0.0),
    // `rgbf 1`: a fully filtering clear colour.
    ("Clear", 1.0, 1.0, 1.0, 1.0),
    ("White", 1.0, 1.0, 1.0, 0.0),
    ("Black", 0.0, 0.0, 0.0, 0.0),
    ("DimGray", 0.329412, 0.329412, 0.329412, 0.0),
    ("DimGrey", 0.329412, 0.329412, 0.329412, 0.0),
    ("Gray", 0.752941, 0.752941, 0.752941, 0.0),
    ("Grey", 0.752941, 0.752941, 0.752941, 0.0),
    ("LightGray", 0.658824, 0.658824, 0.658824, 0.0),
    ("LightGrey", 0.658824, 0.658824, 0.658824, 0.0),
    ("VLightGray", 0.8, 0.8, 0.8, 0.0),
    ("VLightGrey", 0.8, 0.8, 0.8, 0.0),
    ("Aquamarine", 0.439216, 0.858824, 0.576471, 0.0),
    ("Brown", 0.647059, 0.164706, 0.164706, 0.0),
    ("CadetBlue", 0.372549, 0.623529, 0.623529, 0.0),
    ("Coral", 1.0, 0.498039, 0.0, 0.0),
    ("DarkGreen", 0.184314, 0.309804, 0.184314, 0.0),
    ("Firebrick", 0.556863, 0.137255, 0.137255, 0.0),
    ("ForestGreen", 0.137255, 0.556863, 0.137255, 0.0),
    ("Gold", 0.8, 0.498039, 0.196078, 0.0),
    ("Khaki", 0.623529, 0.623529, 0.372549, 0.0),
    ("LightBlue", 0.74902, 0.847059, 0.847059, 0.0),
    ("LimeGreen", 0.196078, 0.8, 0.196078, 0.0),
    ("Maroon", 0.556863, 0.137255, 0.419608, 0.0),
    ("MediumBlue", 0.196078, 0.196078, 0.8, 0.0),
    ("MidnightBlue", 0.184314, 0.184314, 0.309804, 0.0),
    ("Navy", 0.137255, 0.137255, 0.556863, 0.0),
    ("NavyBlue", 0.137255, 0.137255, 0.556863, 0.0),
    ("Orange", 1.0, 0.5, 0.0, 0.0),
    ("OrangeRed", 1.0, 0.25, 0.0, 0.0),
    ("Orchid", 0.858824, 0.439216, 0.858824, 0.0),
    ("Pink", 0.737255, 0.560784, 0.560784, 0.0),
    ("Plum", 0.917647, 0.678431, 0.917647, 0.0),
    ("Salmon", 0.435294, 0.258824, 0.258824, 0.0),
    ("SeaGreen", 0.137255, 0.556863, 0.419608, 0.0),
    ("Sienna", 0.556863, 0.419608, 0.137255, 0.0),
    ("SkyBlue", 0.196078, 0.6, 0.8, 0.0),
    ("SteelBlue", 0.137255, 0.419608, 0.556863, 0.0),
    ("Tan", 0.858824, 0.576471, 0.439216, 0.0),
    ("Turquoise", 0.678431, 0.917647, 0.917647, 0.0),
    ("Violet", 0.309804, 0.184314, 0.309804, 0.0),
    ("VioletRed", 0.8, 0.196078, 0.6, 0.0),
    ("Wheat", 0.847059, 0.847059, 0.74902, 0.0),
    ("YellowGreen", 0.6, 0.8, 0.196078, 0.0),
    ("SummerSky", 0.22, 0.69, 0.87, 0.0),
    ("Brass", 0.71, 0.65, 0.26, 0.0),
    ("Copper", 0.72, 0.45, 0.2, 0.0),
    ("Bronze", 0.55, 0.47, 0.14, 0.0),
    ("Silver", 0.9, 0.91, 0.98, 0.0),
    ("Scarlet", 0.55, 0.09, 0.09, 0.0),
];

/// The colour `<r, g, b, filter, transmit>` named `name` in colors.inc, if it is one of
/// the built-in names.
pub fn lookup(name: &str) -> Option<[f64; 5]> {
    if let Some(n) = name.strip_prefix("Gray") {
        if n.len() == 2 && n.as_bytes()[1] == b'0' || n.len() == 2 && n.as_bytes()[1] == b'5' {
            if let Ok(k) = n.parse::<u32>() {
                if (5..=95).contains(&k) && k % 5 == 0 {
                    let v = k as f64 / 100.0;
                    return Some([v, v, v, 0.0, 0.0]);
                }
            }
        }
    }
    TABLE
        .iter()
        .find(|(n, ..)| *n == name)
        .map(|&(_, r, g, b, f)| [r, g, b, f, 0.0])
}

/// Every built-in name (for "did you mean" hints).
pub fn names() -> impl Iterator<Item = &'static str> {
    TABLE.iter().map(|(n, ..)| *n)
}

#[cfg(test)]
mod tests {
    #[test]
    fn greys_and_names() {
        assert_eq!(super::lookup("Gray50"), Some([0.5, 0.5, 0.5, 0.0, 0.0]));
        assert_eq!(super::lookup("Gray05"), Some([0.05, 0.05, 0.05, 0.0, 0.0]));
        assert_eq!(super::lookup("Gray51"), None);
        assert_eq!(super::lookup("Red"), Some([1.0, 0.0, 0.0, 0.0, 0.0]));
        assert_eq!(super::lookup("Clear").unwrap()[3], 1.0);
    }
}
