//! Scenario files: `sixdof simulate --scenario FILE`.
//!
//! A scenario is a TOML file whose keys are the long options of `sixdof simulate`
//! without their dashes, grouped in sections ([`SECTIONS`]): each value is the text the
//! command line takes (`"30000ft"`, `"10deg/s"`) or a number, an array for an option
//! that may be given more than once, `true` for a flag. The file stands for the command
//! line it spells, so every option has its key and each value goes through the option's
//! own parser; options given on the command line beside `--scenario` replace the file's.
//! Paths in the file (the aircraft file, the outputs, an input's table) are relative to
//! the file's folder. docs/scenario.md describes the format.

use std::collections::{BTreeMap, BTreeSet};
use std::ffi::{OsStr, OsString};
use std::ops::Range;
use std::path::{Path, PathBuf};

use anyhow::{bail, Result};
use clap::{Arg, Args, Command};
use toml::{Spanned, Value};

use crate::commands::simulate::SimulateArgs;

/// The option that names the scenario file.
const SCENARIO: &str = "scenario";

/// The sections of a scenario file and the options each holds.
pub const SECTIONS: [(&str, &[&str]); 6] = [
    ("vehicle", &["aircraft", "xcg", "set", "jsbsim-root"]),
    (
        "world",
        &[
            "atmosphere",
            "ground-elevation",
            "wind",
            "wind-at",
            "gust",
            "turbulence",
            "turbulence-model",
            "seed",
            "earth",
        ],
    ),
    (
        "initial",
        &[
            "trim",
            "untrimmed",
            "altitude",
            "speed",
            "mach",
            "gamma",
            "bank",
            "turn-rate",
            "load-factor",
            "sideslip",
            "pull-up-rate",
            "pull-up",
            "roll-rate",
            "alpha",
            "beta",
            "theta",
            "phi",
            "psi",
            "p",
            "q",
            "r",
            "speed-offset",
            "north",
            "east",
            "latitude",
            "longitude",
            "rates-relative-to",
            "longitudinal-trim",
            "throttle",
            "elevator",
        ],
    ),
    ("inputs", &["input"]),
    ("run", &["duration", "dt", "method"]),
    ("output", &["csv", "csv-columns", "plot", "json"]),
];

/// The options whose value is a path.
const PATHS: [&str; 4] = ["aircraft", "csv", "plot", "jsbsim-root"];

/// A scenario file as written: sections of keys, with their places in the text.
type Sections = BTreeMap<Spanned<String>, BTreeMap<Spanned<String>, Spanned<Value>>>;

/// The command line with a `simulate ... --scenario FILE ...` replaced by the options the
/// file holds, followed by the command line's own; any other command line unchanged. A
/// value of the file that its option's parser refuses is refused with the file's line.
pub fn expand(argv: Vec<OsString>) -> Result<Vec<OsString>> {
    if argv.get(1).map(OsString::as_os_str) != Some(OsStr::new("simulate")) {
        return Ok(argv);
    }
    let (file, rest) = match take_scenario(&argv[2..])? {
        Some(found) => found,
        None => return Ok(argv),
    };
    let command = SimulateArgs::augment_args(Command::new("simulate"));
    let given = given_options(&command, &rest);
    let scenario = Scenario::read(&command, &file)?;
    let mut args = Vec::new();
    for option in scenario.options.iter().filter(|o| !given.contains(&o.key)) {
        for value in &option.values {
            args.push(OsString::from(format!("--{}", option.key)));
            args.extend(value.iter().map(OsString::from));
        }
    }
    args.extend(rest);
    if let Err(error) = command.no_binary_name(true).try_get_matches_from(&args) {
        if let Some(refused) = scenario.refused(&error, &given) {
            return Err(refused);
        }
    }
    let mut expanded = argv[..2].to_vec();
    expanded.extend(args);
    Ok(expanded)
}

/// The scenario file of the arguments after `simulate`, and the other arguments.
fn take_scenario(args: &[OsString]) -> Result<Option<(PathBuf, Vec<OsString>)>> {
    let flag = format!("--{SCENARIO}");
    let mut file = None;
    let mut rest = Vec::new();
    let mut tokens = args.iter();
    while let Some(token) = tokens.next() {
        let text = token.to_string_lossy();
        if text == "--" {
            rest.push(token.clone());
            rest.extend(tokens.by_ref().cloned());
            break;
        }
        let value = if text == flag {
            match tokens.next() {
                Some(value) => value.clone(),
                None => bail!("--{SCENARIO} takes the path of a scenario file"),
            }
        } else if let Some(value) = text.strip_prefix(&format!("{flag}=")) {
            OsString::from(value)
        } else {
            rest.push(token.clone());
            continue;
        };
        if file.replace(PathBuf::from(value)).is_some() {
            bail!("--{SCENARIO} may be given once");
        }
    }
    Ok(file.map(|file| (file, rest)))
}

/// The long names of the options the command line gives (by long or short name).
fn given_options(command: &Command, args: &[OsString]) -> BTreeSet<String> {
    let mut given = BTreeSet::new();
    for token in args {
        let text = token.to_string_lossy();
        if text == "--" {
            break;
        }
        let long = if let Some(name) = text.strip_prefix("--") {
            name.split('=').next().map(str::to_string)
        } else if let Some(short) = text.strip_prefix('-').and_then(|s| s.chars().next()) {
            command
                .get_arguments()
                .find(|a| a.get_short() == Some(short))
                .and_then(|a| a.get_long().map(str::to_string))
        } else {
            None
        };
        given.extend(long);
    }
    given
}

/// A scenario file read: its options in the order of the file's sections.
struct Scenario {
    /// The file's name, for messages.
    name: String,
    /// Its text.
    text: String,
    options: Vec<ScenarioOption>,
}

/// One key of a scenario file.
struct ScenarioOption {
    /// The option's long name.
    key: String,
    /// Where its value is in the file.
    span: Range<usize>,
    /// One per occurrence of the option, `None` for a flag.
    values: Vec<Option<String>>,
}

impl Scenario {
    /// Reads and checks the sections and keys of a scenario file.
    fn read(command: &Command, file: &Path) -> Result<Self> {
        let name = file.display().to_string();
        let text = sixdof::io::read_capped(file)
            .map_err(|e| anyhow::anyhow!("cannot read the scenario {name}: {e}"))?;
        let mut scenario = Scenario {
            name,
            text,
            options: Vec::new(),
        };
        let syntax = |e: toml::de::Error| scenario.at(e.span().unwrap_or(0..0), e.message().trim());
        let top: BTreeMap<Spanned<String>, Spanned<Value>> =
            toml::from_str(&scenario.text).map_err(syntax)?;
        if let Some((key, _)) = top.iter().find(|(_, v)| !v.get_ref().is_table()) {
            let message = format!(
                "`{}` is outside a section: a scenario's keys are in sections, {}",
                key.get_ref(),
                section_names()
            );
            return Err(scenario.at(key.span(), &message));
        }
        let sections: Sections = toml::from_str(&scenario.text).map_err(syntax)?;
        let folder = file.parent().unwrap_or(Path::new(""));
        for (section, keys) in &sections {
            let Some((_, allowed)) = SECTIONS.iter().find(|(s, _)| s == section.get_ref()) else {
                let message = format!(
                    "no section [{}]; the sections are {}",
                    section.get_ref(),
                    section_names()
                );
                return Err(scenario.at(section.span(), &message));
            };
            for (key, value) in keys {
                let key_name = key.get_ref().as_str();
                if !allowed.contains(&key_name) {
                    let home = SECTIONS
                        .iter()
                        .find(|(_, keys)| keys.contains(&key_name))
                        .map_or(String::new(), |(s, _)| format!(" (it belongs in [{s}])"));
                    let message = format!("[{}] has no key `{key_name}`{home}", section.get_ref());
                    return Err(scenario.at(key.span(), &message));
                }
                let Some(arg) = command
                    .get_arguments()
                    .find(|a| a.get_long() == Some(key_name))
                else {
                    return Err(scenario.at(key.span(), &format!("no option --{key_name}")));
                };
                let values = option_values(arg, value.get_ref(), folder)
                    .map_err(|m| scenario.at(value.span(), &format!("{key_name}: {m}")))?;
                scenario.options.push(ScenarioOption {
                    key: key_name.to_string(),
                    span: value.span(),
                    values,
                });
            }
        }
        Ok(scenario)
    }

    /// The error for a place in the file: `FILE:LINE: message`.
    fn at(&self, span: Range<usize>, message: &str) -> anyhow::Error {
        let offset = span.start.min(self.text.len());
        let line = self.text[..offset].matches('\n').count() + 1;
        anyhow::anyhow!("{}:{line}: {message}", self.name)
    }

    /// A parse error of the command line as an error at the file's line, where it is a
    /// value of the file (not one of the command line's own, `given`) that was refused.
    fn refused(&self, error: &clap::Error, given: &BTreeSet<String>) -> Option<anyhow::Error> {
        use clap::error::{ContextKind, ContextValue, ErrorKind};
        if !matches!(
            error.kind(),
            ErrorKind::ValueValidation | ErrorKind::InvalidValue
        ) {
            return None;
        }
        let Some(ContextValue::String(arg)) = error.get(ContextKind::InvalidArg) else {
            return None;
        };
        let long = arg.strip_prefix("--")?.split([' ', '=']).next()?;
        let option = self
            .options
            .iter()
            .find(|o| o.key == long && !given.contains(long))?;
        Some(self.at(
            option.span.clone(),
            &format!("{long}: {}", clap_message(error)),
        ))
    }
}

/// The sections, for a message.
fn section_names() -> String {
    let names: Vec<String> = SECTIONS.iter().map(|(s, _)| format!("[{s}]")).collect();
    names.join(", ")
}

/// The values of one key: one per occurrence of the option, `None` for a flag.
fn option_values(arg: &Arg, value: &Value, folder: &Path) -> Result<Vec<Option<String>>, String> {
    let name = arg.get_long().unwrap_or_default();
    if !arg.get_action().takes_values() {
        return match value {
            Value::Boolean(true) => Ok(vec![None]),
            Value::Boolean(false) => Ok(Vec::new()),
            _ => Err("a flag takes true or false".to_string()),
        };
    }
    let repeatable = matches!(arg.get_action(), clap::ArgAction::Append);
    let items = match value {
        Value::Array(items) if repeatable => items.iter().collect(),
        Value::Array(_) => return Err("takes one value, not a list".to_string()),
        one => vec![one],
    };
    items
        .into_iter()
        .map(|item| {
            let text = match item {
                Value::String(s) => s.clone(),
                Value::Integer(i) => i.to_string(),
                Value::Float(x) => x.to_string(),
                _ => return Err("takes a text such as \"10deg\" or a number".to_string()),
            };
            Ok(Some(relative_to(folder, name, text)))
        })
        .collect()
}

/// A value with its path made relative to the scenario's folder: the path options', and
/// the file of a `CONTROL:table:FILE` input. A built-in aircraft's name stays a name.
fn relative_to(folder: &Path, option: &str, text: String) -> String {
    let join = |path: &str| {
        if Path::new(path).is_absolute() {
            path.to_string()
        } else {
            folder.join(path).display().to_string()
        }
    };
    match option {
        "aircraft" if sixdof::aircraft::builtin::text(&text).is_some() => text,
        _ if PATHS.contains(&option) => join(&text),
        "input" => {
            let fields: Vec<&str> = text.splitn(3, ':').collect();
            match fields.as_slice() {
                [control, "table", rest] => {
                    let (path, unit) = match rest.rsplit_once(':') {
                        Some((path, unit)) if matches!(unit, "deg" | "rad") => {
                            (path, format!(":{unit}"))
                        }
                        _ => (*rest, String::new()),
                    };
                    format!("{control}:table:{}{unit}", join(path))
                }
                _ => text,
            }
        }
        _ => text,
    }
}

/// A parser's message without clap's decoration: its cause where it has one.
fn clap_message(error: &clap::Error) -> String {
    if let Some(cause) = std::error::Error::source(error) {
        return cause.to_string();
    }
    let text = error.to_string();
    let lines: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with("For more information"))
        .collect();
    lines.join(" ").trim_start_matches("error: ").to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every option of `simulate` has its one section, and every key is an option.
    #[test]
    fn every_option_has_one_section() {
        let command = SimulateArgs::augment_args(Command::new("simulate"));
        let options: BTreeSet<&str> = command
            .get_arguments()
            .filter_map(Arg::get_long)
            .filter(|l| *l != SCENARIO)
            .collect();
        let mut keys = BTreeSet::new();
        for (section, names) in SECTIONS {
            for name in names {
                assert!(keys.insert(*name), "{name} is in two sections ({section})");
                assert!(options.contains(name), "[{section}] {name} is no option");
            }
        }
        let missing: Vec<_> = options.difference(&keys).collect();
        assert!(missing.is_empty(), "options without a section: {missing:?}");
    }

    /// docs/scenario.md lists each section's keys as this module does.
    #[test]
    fn the_documented_sections_are_these() {
        let docs = include_str!("../../../docs/scenario.md");
        for (section, keys) in SECTIONS {
            let row = docs
                .lines()
                .find(|l| l.starts_with(&format!("| `[{section}]` |")))
                .unwrap_or_else(|| panic!("docs/scenario.md has no row for [{section}]"));
            let listed: Vec<String> = keys.iter().map(|k| format!("`{k}`")).collect();
            assert_eq!(row, format!("| `[{section}]` | {} |", listed.join(", ")));
        }
    }

    #[test]
    fn table_inputs_and_paths_are_relative_to_the_file() {
        let folder = Path::new("cases");
        assert_eq!(
            relative_to(folder, "input", "elevator:table:stick.csv:deg".into()),
            "elevator:table:cases/stick.csv:deg"
        );
        assert_eq!(
            relative_to(folder, "input", "elevator:table:/abs/stick.csv".into()),
            "elevator:table:/abs/stick.csv"
        );
        assert_eq!(
            relative_to(folder, "input", "elevator:doublet:2deg:1s:1s".into()),
            "elevator:doublet:2deg:1s:1s"
        );
        assert_eq!(relative_to(folder, "aircraft", "navion".into()), "navion");
        assert_eq!(
            relative_to(folder, "aircraft", "ball.toml".into()),
            "cases/ball.toml"
        );
        assert_eq!(
            relative_to(folder, "csv", "out.csv".into()),
            "cases/out.csv"
        );
    }
}
