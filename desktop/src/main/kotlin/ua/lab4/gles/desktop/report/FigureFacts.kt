package ua.lab4.gles.desktop.report

import java.io.File
import ua.lab4.gles.desktop.report.ScreenSet.Screens
import ua.lab4.gles.desktop.screens.ScreenSpec
import ua.lab4.gles.engine.scene.Mode

/**
 * What the report knows about one figure's pictures ([of]): the [screens] chosen and, for each, the [ScreenSpec] of
 * the JSON beside it or null. A drawn (committed) screen's JSON must hold (else [FigureException]: the project's
 * own files are broken). A student's JSON that does not parse, holds a bad value, or names a mode other than the
 * figure's ([expected]) gives one line in [notes] and counts as absent, so the figure says only what the picture
 * cannot contradict. [notes] also carries the screens' own note (which file, or what was not found).
 */
class FigureFacts private constructor(val screens: Screens, val specs: List<ScreenSpec?>, val notes: List<String>) {
    /** Every picture is the student's and came with a JSON that holds: the app's «Знімок для звіту». */
    val fromApp: Boolean get() = screens.own && specs.isNotEmpty() && specs.all { it != null }

    /** What the caption adds: «(змодельований екран, …)» for drawn screens, «(власний знімок …)» for app shots. */
    fun captionNote(texts: ReportTexts): String = when {
        !screens.own -> texts.simulatedScreen
        fromApp -> texts.ownAppShot
        else -> ""
    }

    companion object {
        fun of(screens: Screens, expected: Mode?, specOf: (File) -> File?): FigureFacts {
            val notes = listOfNotNull(screens.note).toMutableList()
            val specs = screens.files.map { picture ->
                val json = specOf(picture) ?: return@map null
                if (!screens.own) return@map committed(json)
                val spec = try {
                    ScreenSpec.read(json)
                } catch (e: ScreenSpec.Invalid) {
                    notes += "lab4 report: ${e.message}; the table under ${picture.name} states only what the " +
                        "picture cannot contradict"
                    return@map null
                }
                if (expected != null && spec.mode != expected) {
                    notes += "lab4 report: $json names the mode ${spec.mode.name}, but ${picture.name} is used for " +
                        "the ${expected.name} figure; the table under it states only what the picture cannot contradict"
                    return@map null
                }
                if (expected != null && !holds(spec, expected)) {
                    notes += "lab4 report: $json: the ${expected.name} state in its snapshot is malformed or out of " +
                        "range; the table under ${picture.name} states only what the picture cannot contradict"
                    return@map null
                }
                spec
            }
            return FigureFacts(screens, specs, notes)
        }

        /**
         * Whether [spec]'s state for [mode] is what the lab took: LightingLab.restore drops a state that is malformed
         * or out of range (the light outside its box, a coefficient past its slider) rather than show it, so a state
         * that does not come back unchanged is not what the picture shows. A mode without controls counts as bad.
         */
        private fun holds(spec: ScreenSpec, mode: Mode): Boolean {
            val scene = spec.lab().scenes.getValue(mode)
            val state = spec.snapshot.sceneStates[mode]
            val controls = spec.snapshot.controls[mode]
            // A light at the camera (Nine Cubes): the state is the flown camera, which the table does not state.
            val placed = scene.traits.lightAtCamera || (state != null && scene.saveState().contentEquals(state))
            // The controls as the codec read them (null when they did not read: the lab shows the mode's defaults).
            return placed && controls != null && scene.controls == controls
        }

        private fun committed(json: File): ScreenSpec = try {
            ScreenSpec.read(json)
        } catch (e: ScreenSpec.Invalid) {
            throw FigureException("${e.message} (redraw with ./lab4 report --make-screens)")
        }
    }
}
