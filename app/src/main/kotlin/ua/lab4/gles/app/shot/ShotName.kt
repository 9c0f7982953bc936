package ua.lab4.gles.app.shot

import java.util.regex.Pattern
import ua.lab4.gles.engine.scene.Mode

/**
 * The report shot's file names, `<stem>-<n>.png` and `.json`: the stem is the names the report looks for, the
 * mode's [Mode.fileStem] (`diffuse`, `specular`, `pyramid`, `cubes`) or `workbench` while the workbench panel is
 * open; n is one more than the largest n already in the folder for that stem (1 in an empty folder), so a new
 * shot never replaces an old one and the numbers follow the order they were taken in. Pure functions.
 */
object ShotName {
    const val WORKBENCH = "workbench"

    fun stem(mode: Mode, workbenchOpen: Boolean): String = if (workbenchOpen) WORKBENCH else mode.fileStem

    /** `<stem>-<n>` with n the next free number among [existing] file names (any extension, any other stems). */
    fun next(stem: String, existing: Collection<String>): String {
        val pattern = Pattern.compile(Pattern.quote(stem) + "-([0-9]{1,9})\\.[A-Za-z]+")
        val largest = existing.mapNotNull { name ->
            pattern.matcher(name).takeIf { it.matches() }?.group(1)?.toInt()
        }.maxOrNull() ?: 0
        return "$stem-${largest + 1}"
    }
}
