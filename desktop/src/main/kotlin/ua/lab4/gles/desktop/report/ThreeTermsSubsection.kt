package ua.lab4.gles.desktop.report

import java.io.File
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/**
 * Subsection 3.7, the three terms of the reflection model: [ThreeTermsFigure]'s picture (rendered in figures/work,
 * deleted after, or the committed renderings) with the coefficient sets (Ka, Kd, Ks) of its three panels stated in
 * the lead; what the rendering has to say goes to [write]'s note.
 */
object ThreeTermsSubsection {
    fun write(out: FigureWriter, root: File, figures: File, note: (String) -> Unit) {
        val n = out.numbers.nextFigure("terms")
        val work = File(figures, "work")
        val image = ThreeTermsFigure.compose(work, root, out.language, note)
        work.deleteRecursively()
        val uk = out.uk
        val letters = if (uk) listOf("а", "б", "в") else listOf("a", "b", "c")
        val sets = coefficientSets().withIndex().joinToString("; ") { (i, c) ->
            "${letters[i]}) (${k(c, out.language)})"
        }
        val title = if (uk) {
            "Ілюстрація трьох складових моделі відбиття світла"
        } else {
            "The three terms of the reflection model"
        }
        out.subsection(
            "3.7 $title",
            if (uk) {
                "Як у теоретичній частині завдання: піраміда з коефіцієнтами (Ka, Kd, Ks) = $sets (рисунок $n)."
            } else {
                "As in the task's theory: the pyramid with (Ka, Kd, Ks) = $sets (figure $n)."
            }
        )
        val caption = if (uk) {
            "Тільки дифузна (а), дифузна та фонова (б), усі три складові (в)"
        } else {
            "Diffuse only (a), diffuse and ambient (b), all three terms (c)"
        }
        out.figure(out.place(image, "three-terms"), n, caption)
    }

    /** The Pyramid's start controls under each of [ThreeTermsFigure.PRESETS]. */
    private fun coefficientSets(): List<LightingControls> {
        val start = LightingLab().scenes.getValue(Mode.PYRAMID).defaultControls
        return ThreeTermsFigure.PRESETS.map { it.applyTo(start, start) }
    }

    /** «Ka, Kd, Ks» with one decimal. */
    private fun k(c: LightingControls, language: ReportLanguage) =
        listOf(c.ka, c.kd, c.ks).joinToString(", ") { language.number(it.toDouble(), 1) }
}
