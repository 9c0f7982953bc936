package ua.lab4.gles.engine.scene

/**
 * The app's four modes, in menu order (the assignment's myWorkMode values). A closed set: `when` is exhaustive.
 * Each mode's name and file stem are written here once; the app's `mode_<name>` strings (values and values-uk),
 * the preview's title and the report's names are checked against [title] by ModeNamesTest.
 */
public enum class Mode(
    /** The file name stem of the mode's pictures (`shots`, the phone screens, the report's figures): cubes.png. */
    public val fileStem: String,
    /** The assignment's name of the mode, as the menu, the preview's title and the report show it (every language). */
    public val title: String
) {
    DIFFUSE("diffuse", "Diffuse lighting"),
    SPECULAR("specular", "Specular lighting"),
    PYRAMID("pyramid", "Pyramid"),
    NINE_CUBES("cubes", "Nine Cubes");

    public companion object {
        /**
         * The mode called [name] on a command line, or null: its [fileStem] or an obvious other spelling (any case,
         * `_` or `-`, the enum's name, "nine-cubes", "ninecubes").
         */
        public fun ofCliName(name: String): Mode? {
            val n = name.trim().lowercase().replace('_', '-')
            return entries.firstOrNull { it.fileStem == n || it.name.lowercase().replace('_', '-') == n }
                ?: NINE_CUBES.takeIf { n == "ninecubes" }
        }
    }
}
