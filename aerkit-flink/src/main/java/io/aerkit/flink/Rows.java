package io.aerkit.flink;

/**
 * What the chain operator hands to the result sink for one recording's folder: {@link #OPEN} a
 * result file with its header (the recording starts), {@link #APPEND} rows to it, or write
 * {@link #SUMMARY} (summary.json, last: the folder is complete). A Flink POJO.
 */
public final class Rows {
    public static final int OPEN = 0;
    public static final int APPEND = 1;
    public static final int SUMMARY = 2;

    /** The recording's output folder, relative to the output root. */
    public String recording;
    public int op;
    /** The result file, relative to the recording's folder (summary.json for {@link #SUMMARY}). */
    public String file;
    public String text;

    public Rows() { }

    public Rows(String recording, int op, String file, String text) {
        this.recording = recording;
        this.op = op;
        this.file = file;
        this.text = text;
    }
}
