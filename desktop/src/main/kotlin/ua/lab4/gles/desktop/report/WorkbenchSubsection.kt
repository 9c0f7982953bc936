package ua.lab4.gles.desktop.report

import ua.lab4.gles.engine.lighting.PhongTerms

/**
 * Subsection 3.6, the workbench and the vector probe on the Pyramid's highlight: the screen, and under it the
 * probe's table from the screen's JSON. A composed screen must show its probe ([FigureException] when its JSON is
 * missing or holds none); a student's shot may have none, and for the app's shot that is one line to [note].
 */
object WorkbenchSubsection {
    /** Writes the subsection (nothing without a screen); returns the probe's numbers, null without a probe. */
    fun write(out: FigureWriter, facts: FigureFacts, screens: ScreenSet, note: (String) -> Unit): PhongTerms? {
        val file = facts.screens.files.firstOrNull() ?: return null
        val spec = facts.specs.first()
        val read = when {
            facts.screens.own -> spec?.let { ProbeLabels.read(it) }
            spec == null -> throw FigureException("$file has no JSON beside it: the probe figure needs its probe")
            else -> ProbeLabels.required(spec, screens.specOf(file)!!)
        }
        if (facts.fromApp && read == null) {
            note("lab4 report: ${screens.specOf(file)} records no probe: no probe table under ${file.name}")
        }
        val n = out.numbers.nextFigure("workbench")
        val uk = out.uk
        out.subsection(
            "3.6 ${if (uk) "Панель «Параметри» і зонд векторів" else "The workbench and the vector probe"}",
            if (uk) {
                "Панель «Параметри» (кнопка з повзунками) змінює Ka, Kd, Ks, p, kq, I і кольори; зонд у точці грані " +
                    "піраміди показує вектори N (біла стрілка), L (жовта, до світла), R (рожева, відбитий промінь) і " +
                    "V (блакитна, до камери), а підказка – кути θ, α та кожну складову (рисунок $n)."
            } else {
                "The workbench (the sliders button) sets Ka, Kd, Ks, p, kq, I and the colours; the probe on a face " +
                    "of the pyramid shows N (white arrow), L (yellow, to the light), R (pink, the reflected ray) and " +
                    "V (cyan, to the camera), and the hint the angles θ, α and each term (figure $n)."
            }
        )
        val caption = if (uk) "Зонд векторів N, L, R, V на піраміді" else "The probe's N, L, R, V on the pyramid"
        out.figure(out.place(file, "workbench"), n, caption + facts.captionNote(out.texts))
        val terms = read?.first ?: return null
        val title = if (uk) "Зонд у точці відблиску піраміди" else "The probe on the pyramid's highlight"
        ProbeTable.write(out.doc, out.tableCaption(title), terms, out.texts)
        return terms
    }
}
