//! `figures`: draws the evaluation's figures (SVG and PNG) from the files of `agent eval
//! --out-dir` and `agent train-predictor --json`.

use clap::Parser;
use std::path::PathBuf;

/// Draws the figures of docs/results.md.
#[derive(Debug, Parser)]
#[command(name = "figures", version, about)]
struct Cli {
    /// The main evaluation's --out-dir (KC-TD3 runs and per-session tables).
    #[arg(long)]
    runs: Option<PathBuf>,
    /// The ablations' --out-dir.
    #[arg(long)]
    ablations: Option<PathBuf>,
    /// An --out-dir of the trade-off figure (repeat: one per loss setting).
    #[arg(long)]
    tradeoff: Vec<PathBuf>,
    /// The predictor comparison of `agent train-predictor --json`.
    #[arg(long)]
    predictors: Option<PathBuf>,
    /// A JSON file of `agent eval --json` with held-out rows, for the pooled CCDF with its bands
    /// (repeat; where files share a row, the first file's is drawn).
    #[arg(long)]
    held_out: Vec<PathBuf>,
    /// TrueType font for labels.
    #[arg(long, default_value = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")]
    font: PathBuf,
    /// Episodes in the moving average of training curves.
    #[arg(long, default_value_t = 9)]
    smooth: usize,
    /// Output folder.
    #[arg(long, default_value = "docs/figures")]
    out: PathBuf,
}

fn main() -> anyhow::Result<()> {
    let c = Cli::parse();
    let written = tools::figures::render_all(&tools::figures::Inputs {
        runs: c.runs,
        ablations: c.ablations,
        tradeoff: c.tradeoff,
        predictors: c.predictors,
        held_out: c.held_out,
        font: c.font,
        smooth: c.smooth.max(1),
        out: c.out,
    })?;
    for p in written {
        println!("{}", p.display());
    }
    Ok(())
}
