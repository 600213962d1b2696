package qsoccer.cli;

import qsoccer.experiment.ExperimentRunner;

/**
 * An experiment's progress on a {@link Progress}: each report is shown, and a block evaluated or
 * a reference team done (the runner's words say which) is a milestone, a line in a log.
 */
final class ExperimentProgress implements ExperimentRunner.ProgressListener {
    private final Progress progress;

    ExperimentProgress(Progress progress) {
        this.progress = progress;
    }

    @Override
    public void progress(String what, double shareDone) {
        if (isMilestone(what)) {
            progress.milestone(what, shareDone);
        } else {
            progress.show(what, shareDone);
        }
    }

    @Override
    public void note(String line) {
        progress.note(line);
    }

    /** Whether the runner's report ends a block ({@code proposed seed 2: block 3/7, evaluated}) or a reference team. */
    static boolean isMilestone(String what) {
        return what.contains(", evaluated") || what.startsWith("reference ");
    }

    /** The line an interrupted experiment leaves: what is saved, and that the same command resumes. */
    static String interruptMessage(java.nio.file.Path out) {
        return "interrupted: the finished blocks are saved in " + out + " (results.csv, models/); run the same"
                + " command again to resume from them";
    }
}
