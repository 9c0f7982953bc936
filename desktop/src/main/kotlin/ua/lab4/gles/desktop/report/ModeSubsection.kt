package ua.lab4.gles.desktop.report

import ua.lab4.gles.desktop.report.ScreenSet.ScreenKind
import ua.lab4.gles.engine.scene.Mode

/**
 * Subsections 3.2–3.5, one a mode: its lead paragraph and formula reference ([ModeTexts]), its screens (one, or
 * several side by side as one picture) with their caption, and the parameter table [ParameterRows] makes from the
 * [FigureFacts]. Nothing when the mode has no screen at all.
 */
object ModeSubsection {
    /** How many screens a mode's figure shows: three moments of the Pyramid, Nine Cubes before and after. */
    fun shown(mode: Mode): Int = when (mode) {
        Mode.PYRAMID -> 3
        Mode.NINE_CUBES -> 2
        Mode.DIFFUSE, Mode.SPECULAR -> 1
    }

    fun write(out: FigureWriter, mode: Mode, kind: ScreenKind, section: String, facts: FigureFacts) {
        val chosen = facts.screens.files
        if (chosen.isEmpty()) return
        val texts = out.texts
        val name = texts.modes.getValue(mode)
        val n = out.numbers.nextFigure(kind.prefix)
        val formula = out.numbers.formulas[mode.name]
        out.subsection("$section $name", ModeTexts.lead(mode, out.uk, n, formula, chosen.size))
        val picture = chosen.singleOrNull()?.let { out.place(it, kind.prefix) }
            ?: out.place(FigureImage.row(chosen), kind.prefix)
        val caption = ModeTexts.caption(mode, facts, texts, out.language)
        out.figure(picture, n, caption + facts.captionNote(texts))
        ParameterRows.of(mode, facts, texts).write(out.doc, out.tableCaption(texts.parametersOf.format(name)))
    }
}
